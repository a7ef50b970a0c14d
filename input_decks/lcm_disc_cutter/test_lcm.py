#!/usr/bin/python3
"""Tests of lcm.py's sweep machinery: the statistics of the steady window (batch-means standard
error, the phases' and draws' combination, the weighted trend, the speed change of sweeps and
their replicates) against hand-computed values, the run folders' names, the lattice phase's deck,
the finished-run test behind --reuse, a stopped run's wall time and resume (with a stand-in for
kerf), crushed_zone.py on a made-up Exodus file, and (with KERF set to the kerf binary) a tiny
sweep at two phases on two jobs that --reuse then takes back without running kerf again, one at
two draws, and one resumed from a checkpoint.

  KERF=build/kerf /usr/bin/python3 test_lcm.py
"""
import csv, math, os, shutil, subprocess, sys, tempfile, unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import lcm  # noqa: E402


def statements(text):
    """A deck's lines without its comments."""
    return [l for l in text.splitlines() if not l.startswith("#")]


def cli_error(*options):
    """lcm.py's exit code and stderr for a tiny sweep with these options (into a fresh folder)."""
    r = subprocess.run([sys.executable, os.path.join(HERE, "lcm.py"), "--variant", "tiny", *options,
                        "--out", os.path.join(tempfile.mkdtemp(), "sweep")], capture_output=True, text=True)
    return r.returncode, r.stderr


def run_of(normal):
    return dict(normal=normal, rolling=[0.1 * x for x in normal], side=0.0, finite=True, wall=1.0, rows=[])


class Statistics(unittest.TestCase):
    def test_standard_error_of_a_constant_is_zero(self):
        self.assertEqual(lcm.standard_error(lcm.batch_means([5.0] * 80)), 0.0)

    def test_standard_error_is_the_batch_means_spread(self):
        # 8 batches of 10 equal samples, batch k at value k: the batch means 0..7 have a standard
        # deviation sqrt(6) (sample variance of 0..7 is 6), so the error is sqrt(6 / 8).
        values = [float(k) for k in range(8) for _ in range(10)]
        self.assertAlmostEqual(lcm.standard_error(lcm.batch_means(values)), math.sqrt(6.0 / 8.0), places=12)

    def test_standard_error_ignores_the_order_inside_a_batch(self):
        # std/sqrt(n) would see 80 samples alternating 0, 2 (std 1.006); the batch means are all 1.
        values = [0.0, 2.0] * 40
        self.assertEqual(lcm.standard_error(lcm.batch_means(values)), 0.0)

    def test_two_phases_average_their_means_and_count_their_spread(self):
        row = lcm.combine(6.0, [run_of([100.0] * 80), run_of([200.0] * 80)])
        self.assertEqual(row["normal_kN"], 150.0)
        self.assertEqual(row["phases"], 2)
        self.assertEqual(row["phase_normals_kN"], "100.0 200.0")
        self.assertEqual(row["samples"], 160)
        self.assertEqual(row["side_kN"], 0.0)
        # 16 batch means, 8 at 100 and 8 at 200: sample std 50 sqrt(16/15), over sqrt(16).
        self.assertAlmostEqual(row["normal_se_kN"], 50.0 * math.sqrt(16.0 / 15.0) / 4.0, places=12)
        self.assertAlmostEqual(row["rolling_kN"], 15.0, places=12)

    def test_draws_average_within_each_phase_and_count_their_scatter(self):
        # Phase by phase, each phase's two draws in a row: phase 0 at 100 and 120, phase 1 at 200 and 180.
        row = lcm.combine(6.0, [run_of([100.0] * 80), run_of([120.0] * 80), run_of([200.0] * 80),
                                run_of([180.0] * 80)], draws=2)
        self.assertEqual(row["normal_kN"], 150.0)
        self.assertEqual((row["phases"], row["draws"]), (2, 2))
        self.assertEqual(row["phase_normals_kN"], "110.0 190.0")
        self.assertEqual(row["samples"], 320)
        # Each draw 10 kN from its phase's mean: 4 x 100 over 2 (phases) x 1 degrees of freedom = 200,
        # over 4 runs: sqrt(50).
        self.assertAlmostEqual(row["replicate_se_kN"], math.sqrt(50.0), places=12)
        self.assertTrue(math.isnan(lcm.combine(6.0, [run_of([100.0] * 80)])["replicate_se_kN"]))

    def test_mirror_phases_are_replicates_of_one_lattice_position(self):
        self.assertEqual([lcm.lattice_position(k, 4) for k in range(4)], [0, 1, 2, 1])
        self.assertEqual([lcm.lattice_position(k, 3) for k in range(3)], [0, 1, 1])
        self.assertEqual([lcm.lattice_position(k, 2) for k in range(2)], [0, 1])
        # Four phases at 100, 150, 200, 170 kN: phases 1 and 3 (dx/4, 3dx/4) one position, 10 kN
        # from its mean each: 200 over 1 degree of freedom, over 4 runs: sqrt(50).
        row = lcm.combine(7.0, [run_of([m] * 80) for m in (100.0, 150.0, 200.0, 170.0)])
        self.assertEqual((row["phases"], row["draws"]), (4, 1))
        self.assertEqual(row["normal_kN"], 155.0)
        self.assertAlmostEqual(row["replicate_se_kN"], math.sqrt(50.0), places=12)
        self.assertTrue(math.isnan(lcm.combine(7.0, [run_of([m] * 80) for m in (100.0, 150.0)])["replicate_se_kN"]))

    def test_the_error_of_a_mean_is_the_larger_of_batch_means_and_replicates(self):
        self.assertEqual(lcm.mean_error(dict(normal_se_kN=3.0)), 3.0)  # sweeps written before --draws
        self.assertEqual(lcm.mean_error(dict(normal_se_kN=3.0, replicate_se_kN=float("nan"))), 3.0)
        self.assertEqual(lcm.mean_error(dict(normal_se_kN=3.0, replicate_se_kN=7.0)), 7.0)
        self.assertEqual(lcm.mean_error(dict(normal_se_kN=3.0, replicate_se_kN=2.0)), 3.0)

    def test_trend_of_an_exact_line(self):
        rows = [dict(penetration_mm=p, normal_kN=100.0 + 10.0 * p, normal_se_kN=5.0) for p in (3, 4, 6, 7)]
        slope, slope_se, p_mean, f_mean = lcm.trend(rows)
        self.assertAlmostEqual(slope, 10.0, places=12)
        self.assertAlmostEqual(p_mean, 5.0, places=12)
        self.assertAlmostEqual(f_mean, 150.0, places=12)
        # sum of w (p - 5)^2 = (4 + 1 + 1 + 4) / 25 = 0.4
        self.assertAlmostEqual(slope_se, 1.0 / math.sqrt(0.4), places=12)

    def test_trend_weights_the_precise_means(self):
        # The imprecise point at 7 mm (se 1000) barely moves the slope of the other three's line.
        rows = [dict(penetration_mm=p, normal_kN=100.0 + 10.0 * p, normal_se_kN=1.0) for p in (3, 4, 6)]
        rows.append(dict(penetration_mm=7, normal_kN=0.0, normal_se_kN=1000.0))
        self.assertAlmostEqual(lcm.trend(rows)[0], 10.0, delta=0.01)


class Folders(unittest.TestCase):
    def test_phases_then_draws_name_the_run_folders(self):
        self.assertEqual(lcm.run_folder("out", 6, 0), os.path.join("out", "p6"))
        self.assertEqual(lcm.run_folder("out", 6, 1), os.path.join("out", "p6-y1"))
        self.assertEqual(lcm.run_folder("out", 6, 0, 2), os.path.join("out", "p6-d2"))
        self.assertEqual(lcm.run_folder("out", 6.5, 1, 1), os.path.join("out", "p6.5-y1-d1"))

    def test_draws_need_a_positive_last_safety_factor(self):
        code, err = cli_error("--draws", "0")
        self.assertEqual(code, 2)
        self.assertIn("--draws must be at least 1", err)
        code, err = cli_error("--safety-factor", "0.05", "--draws", "6")
        self.assertEqual(code, 2)
        self.assertIn("--draws 6: the last draw's Safety Factor 0.05 - 5 x 0.01 is not positive", err)


class Decks(unittest.TestCase):
    ARGS = ("narrow-full", 6, 5.0, "tension-compression", "fixed", 0.03, "pals-keep", 1.0)

    def test_the_first_phase_is_the_centred_disc(self):
        text = lcm.deck(*self.ARGS)[0]
        disc = text[text.index("    Disc:"):text.index("    Floor:")]
        self.assertIn("Position X", disc)
        self.assertNotIn("Position Y", disc)  # the default 0: midway between two rows of points
        self.assertNotIn("DISCY", text)

    def test_a_later_phase_moves_only_the_disc_across_the_lattice(self):
        centred = statements(lcm.deck(*self.ARGS)[0])
        moved = statements(lcm.deck(*self.ARGS, disc_y=0.0025)[0])
        self.assertEqual([l for l in moved if l not in centred], ['      Position Y: "0.0025"'])
        self.assertEqual([l for l in centred if l not in moved], [])

    def test_numerical_damping_adds_one_solver_line_and_none_by_default(self):
        plain = statements(lcm.deck(*self.ARGS)[0])
        damped = statements(lcm.deck(*self.ARGS, damping=0.005)[0])
        self.assertEqual([l for l in damped if l not in plain], ["      Numerical Damping: 0.005"])
        self.assertEqual(damped.index("      Numerical Damping: 0.005"), damped.index("      Safety Factor: 0.7") + 1)
        self.assertFalse(any("Numerical Damping" in l for l in plain))

    def test_contact_damping_goes_to_the_fragments_model_only(self):
        plain = statements(lcm.deck(*self.ARGS)[0])
        text = lcm.deck(*self.ARGS, contact_damping=0.5)[0]
        self.assertEqual([l for l in statements(text) if l not in plain], ["        Damping Ratio: 0.5"])
        fragments = text[text.index("      Fragments:"):text.index("    Interactions:")]
        self.assertIn("Damping Ratio: 0.5", fragments)
        self.assertFalse(any("Damping Ratio" in l for l in plain))
        code, err = cli_error("--contact-damping", "1.5")
        self.assertEqual(code, 2)
        self.assertIn("--contact-damping 1.5: expected a fraction of critical damping", err)

    def test_fragment_friction_changes_the_fragments_coefficient_only(self):
        plain = statements(lcm.deck(*self.ARGS)[0])
        text = lcm.deck(*self.ARGS, fragment_friction=0.0, contact_damping=0.5)[0]
        changed = [l for l in statements(text) if l not in plain]
        self.assertEqual(changed, ["        Friction Coefficient: 0", "        Damping Ratio: 0.5"])
        fragments = text[text.index("      Fragments:"):text.index("    Interactions:")]
        self.assertIn("        Friction Coefficient: 0\n", fragments)
        self.assertEqual(text.count("Friction Coefficient: 0.5"), plain.count("      Friction Coefficient: 0.5"))
        code, err = cli_error("--fragment-friction", "-1")
        self.assertEqual(code, 2)
        self.assertIn("--fragment-friction -1: expected a friction coefficient >= 0", err)

    def test_fragment_friction_model_goes_to_the_fragments_model_only(self):
        plain = statements(lcm.deck(*self.ARGS)[0])
        text = lcm.deck(*self.ARGS, fragment_friction_model="Stick Slip", contact_damping=0.5)[0]
        self.assertEqual([l for l in statements(text) if l not in plain],
                         ['        Friction Model: "Stick Slip"', "        Damping Ratio: 0.5"])
        fragments = text[text.index("      Fragments:"):text.index("    Interactions:")]
        self.assertIn('        Friction Coefficient: 0.5\n        Friction Model: "Stick Slip"\n', fragments)
        other = lcm.deck(*self.ARGS, fragment_friction=0.3, fragment_friction_model="Stick Slip")[0]
        self.assertIn('        Friction Coefficient: 0.3\n        Friction Model: "Stick Slip"\n', other)

    def test_disc_friction_names_the_model_on_the_disc_only(self):
        plain = statements(lcm.deck(*self.ARGS)[0])
        text = lcm.deck(*self.ARGS, disc_friction="Stick Slip")[0]
        self.assertEqual([l for l in statements(text) if l not in plain], ['      Friction Model: "Stick Slip"'])
        disc = text[text.index("    Disc:"):text.index("    Floor:")]
        self.assertIn('Friction Model: "Stick Slip"', disc)
        free = statements(lcm.deck(*self.ARGS, disc_spin="free")[0])
        self.assertEqual([l for l in free if l not in plain], ["      Free Spin: true", "      Moment of Inertia: 2"])
        self.assertEqual(free.index("      Free Spin: true"), free.index("      Rolling: true") + 1)

    def test_elastic_slip_is_a_fraction_of_dx_after_the_disc_friction_model(self):
        stick = statements(lcm.deck(*self.ARGS, disc_friction="Stick Slip")[0])
        slip = statements(lcm.deck(*self.ARGS, disc_friction="Stick Slip", elastic_slip=0.05)[0])
        self.assertEqual([l for l in slip if l not in stick], ["      Elastic Slip: 0.00025"])  # 0.05 x 5 mm
        self.assertEqual(slip.index("      Elastic Slip: 0.00025"), slip.index('      Friction Model: "Stick Slip"') + 1)
        code, err = cli_error("--elastic-slip", "0.05")
        self.assertEqual(code, 2)
        self.assertIn("only with --disc-friction", err)

    def test_energy_scaling_keeps_the_papers_deck_and_scales_both_stretches_at_a_finer_horizon(self):
        # At the paper's horizon (16 mm) the scaled stretches are the paper's: the deck is byte-identical,
        # so runs of the scene's sweep stand for the energy-scaled setting at Δx = 5 mm.
        energy = self.ARGS[:4] + ("energy",) + self.ARGS[5:]  # ARGS with --stretch-scaling energy
        self.assertEqual(lcm.deck(*energy)[0], lcm.deck(*self.ARGS)[0])
        # At delta = 12 mm both s_c (0.0022) and s_cc (0.03) grow by sqrt(16/12), and nothing else changes.
        fine_fixed = statements(lcm.deck("narrow-fine", *self.ARGS[1:])[0])
        fine_energy = statements(lcm.deck("narrow-fine", *energy[1:])[0])
        self.assertEqual([l for l in fine_energy if l not in fine_fixed],
                         ["      Critical Stretch: 0.00254034", "      Critical Compressive Stretch: 0.034641"])
        self.assertEqual(len(fine_energy), len(fine_fixed))

    def test_safety_factor_replaces_only_the_solver_line(self):
        plain = statements(lcm.deck(*self.ARGS)[0])
        other = statements(lcm.deck(*self.ARGS, safety_factor=0.69)[0])
        self.assertEqual([l for l in other if l not in plain], ["      Safety Factor: 0.69"])
        self.assertEqual([l for l in plain if l not in other], ["      Safety Factor: 0.7"])
        # with damping too, the damping line still follows the solver's Safety Factor line
        both = statements(lcm.deck(*self.ARGS, damping=0.005, safety_factor=0.69)[0])
        self.assertEqual(both.index("      Numerical Damping: 0.005"), both.index("      Safety Factor: 0.69") + 1)

    def test_stop_at_ends_the_run_with_the_disc_centre_there(self):
        text, x0, travel = lcm.deck(*self.ARGS, stop_at=0.5)
        self.assertAlmostEqual(x0 + travel, 0.5 * lcm.VARIANTS["narrow-full"]["lx"], places=12)
        final = float(text.split("Final Time: ")[1].split()[0])
        self.assertAlmostEqual(final, travel / 5.0, places=12)
        full = lcm.deck(*self.ARGS)
        self.assertEqual(full[1], x0)
        self.assertGreater(full[2], travel)
        rows = [dict(time=repr(k * 1e-4)) for k in range(2000)]
        window = lcm.steady(rows, x0, travel, 5.0, 0.2, end=0.5)
        xc = [x0 + 5.0 * float(r["time"]) for r in window]
        self.assertGreaterEqual(min(xc), 0.05)
        self.assertLessEqual(max(xc), 0.10)
        self.assertGreater(max(xc), 0.099)

    def test_a_dwell_holds_the_disc_where_the_run_would_stop(self):
        stop, x0, travel = lcm.deck(*self.ARGS, stop_at=0.5)
        dwell, x0_dwell, travel_dwell = lcm.deck(*self.ARGS, stop_at=0.5, dwell=0.01)
        self.assertEqual((x0_dwell, travel_dwell), (x0, travel))
        t_stop = travel / 5.0
        self.assertEqual([l for l in statements(dwell) if l not in statements(stop)],
                         ['      Position X: "%r + 5.0*min(t, %r)"' % (x0, t_stop), "    Final Time: %r" % (t_stop + 0.01)])
        with tempfile.TemporaryDirectory() as run:
            with open(os.path.join(run, "lcm.yaml"), "w") as f:
                f.write(dwell)
            got_x0, speed, lx, end = lcm.run_motion(run)
            self.assertEqual((got_x0, speed), (x0, 5.0))
            self.assertAlmostEqual(end, 0.5, places=12)  # the window ends at the stop, not at the final time
            code, err = cli_error("--dwell", "10")
            self.assertEqual(code, 2)
            self.assertIn("only with --stop-at", err)
        # 300 kN while cutting, then 200 and 100 kN over the dwell's two 2 ms blocks (outputs every 0.1 ms)
        rows = [dict(time=repr(k * 1e-4), normal=repr(1000.0 * (300 if k < 100 else 200 if k < 120 else 100)))
                for k in range(140)]
        cut, blocks = lcm.dwell_relaxation(rows, 0.01, 0.004)
        self.assertAlmostEqual(cut, 300.0, places=9)
        self.assertEqual(len(blocks), 2)
        self.assertAlmostEqual(blocks[0], 200.0, places=9)
        self.assertAlmostEqual(blocks[1], 100.0, places=9)

    def test_finished_needs_the_same_deck_and_the_whole_history(self):
        text, _, travel = lcm.deck(*self.ARGS)
        final = travel / 5.0
        with tempfile.TemporaryDirectory() as run:
            with open(os.path.join(run, "lcm.yaml"), "w") as f:
                f.write(text)
            def history(t_end):
                with open(os.path.join(run, "lcm_Disc.csv"), "w") as f:
                    f.write("time,normal,rolling,side\n")
                    for k in range(11):
                        f.write("%r,1,1,0\n" % (t_end * k / 10))
            history(final)
            self.assertIsNotNone(lcm.finished(run, text, final))
            history(0.5 * final)  # a run that stopped half way
            self.assertIsNone(lcm.finished(run, text, final))
            history(final)
            self.assertIsNone(lcm.finished(run, text.replace("0.03", "0.04"), final))  # another deck
            self.assertIsNotNone(lcm.finished(run, "# another comment\n" + text, final))  # comments do not run

    def test_a_longer_run_of_the_deck_is_taken_back_cut_at_its_final_time(self):
        full, _, travel = lcm.deck(*self.ARGS)
        short, _, short_travel = lcm.deck(*self.ARGS, stop_at=0.5)
        final, short_final = travel / 5.0, short_travel / 5.0
        self.assertNotEqual(full, short)
        with tempfile.TemporaryDirectory() as run:
            def ran(text):  # that deck, with a history to the full run's end
                with open(os.path.join(run, "lcm.yaml"), "w") as f:
                    f.write(text)
                with open(os.path.join(run, "lcm_Disc.csv"), "w") as f:
                    f.write("time,normal,rolling,side\n")
                    for k in range(101):
                        f.write("%r,1,1,0\n" % (final * k / 100))
            ran(full)
            rows = lcm.finished(run, short, short_final)
            self.assertIsNotNone(rows)
            interval = final / 100
            self.assertLessEqual(float(rows[-1]["time"]), short_final + 0.5 * interval)
            self.assertGreater(float(rows[-1]["time"]), short_final - interval)
            self.assertEqual(len(lcm.finished(run, full, final)), 101)
            # A run that stopped earlier does not stand for a longer one, nor a longer run of another deck.
            ran(short)
            self.assertIsNone(lcm.finished(run, full, final))
            ran(full.replace("0.03", "0.04"))
            self.assertIsNone(lcm.finished(run, short, short_final))


class SpeedChange(unittest.TestCase):
    """compare.py --speed-change on two made-up sweeps: FAST at 5 m/s over the whole cut, SLOW at
    2.5 m/s stopped half way (--stop-at 0.5), two lattice phases each."""
    ARGS = ("narrow-coarse", 7, "tension-compression", "fixed", 0.03, "pals-keep", 1.0)

    def sweep(self, root, speed, stop_at, normal_of_phase, draw=0):
        """A sweep folder whose runs' normal force is normal_of_phase[k](disc centre x) kN (that
        draw's runs, at its Safety Factor)."""
        for k, normal_of in enumerate(normal_of_phase):
            text, x0, travel = lcm.deck(self.ARGS[0], self.ARGS[1], speed, *self.ARGS[2:], stop_at=stop_at,
                                        safety_factor=0.7 - draw * lcm.DRAW_STEP)
            run = lcm.run_folder(root, 7, k, draw)
            os.makedirs(run)
            with open(os.path.join(run, "lcm.yaml"), "w") as f:
                f.write(text)
            with open(os.path.join(run, "lcm_Disc.csv"), "w") as f:
                f.write("time,normal,rolling,side\n")
                for j in range(401):
                    t = travel / speed * j / 400
                    fn = normal_of(x0 + speed * t)
                    f.write("%r,%r,%r,0\n" % (t, 1000.0 * fn, 100.0 * fn))

    def setUp(self):
        self.root = tempfile.mkdtemp()
        self.fast, self.slow = os.path.join(self.root, "fast"), os.path.join(self.root, "slow")
        # FAST's phase 0 drops to 100 kN after x = 0.1 m, where SLOW's window (0.05-0.10 m) ends:
        # only the common window may count.
        self.sweep(self.fast, 5.0, None, [lambda x: 200.0 if x <= 0.1 else 100.0, lambda x: 100.0])
        self.sweep(self.slow, 2.5, 0.5, [lambda x: 180.0, lambda x: 110.0])

    def tearDown(self):
        shutil.rmtree(self.root)

    def test_pairs_the_phases_over_the_common_window(self):
        (r,) = lcm.speed_change(self.fast, self.slow)
        self.assertEqual(r["penetration_mm"], 7.0)
        self.assertAlmostEqual(r["end"], 0.5, places=9)
        self.assertEqual(r["phases"], [0, 1])
        self.assertEqual((r["fast"]["speed"], r["slow"]["speed"]), (5.0, 2.5))
        for got, want in zip(r["fast"]["phase_normals"] + r["slow"]["phase_normals"], [200, 100, 180, 110]):
            self.assertAlmostEqual(got, want, places=9)
        self.assertAlmostEqual(r["fast"]["normal"], 150.0, places=9)
        self.assertAlmostEqual(r["slow"]["normal"], 145.0, places=9)
        self.assertAlmostEqual(r["normal_change"], -1.0 / 30.0, places=9)
        self.assertAlmostEqual(r["rolling_change"], -1.0 / 30.0, places=9)
        # Each side's 16 batch means, 8 at each phase's value: std (difference / 2) sqrt(16/15), over 4.
        se_fast, se_slow = 50.0 * math.sqrt(16.0 / 15.0) / 4.0, 35.0 * math.sqrt(16.0 / 15.0) / 4.0
        self.assertAlmostEqual(r["fast"]["se"], se_fast, places=9)
        self.assertAlmostEqual(r["slow"]["se"], se_slow, places=9)
        self.assertAlmostEqual(r["normal_change_se"], (145.0 / 150.0) * math.hypot(se_fast / 150.0, se_slow / 145.0),
                               places=9)

    def test_replicates_count_their_scatter_about_each_phase(self):
        # A second draw at each speed (e.g. a slightly different step); SLOW2 lacks phase 1's run,
        # which then counts in no folder.
        fast2, slow2 = os.path.join(self.root, "fast2"), os.path.join(self.root, "slow2")
        self.sweep(fast2, 5.0, None, [lambda x: 180.0, lambda x: 120.0])
        self.sweep(slow2, 2.5, 0.5, [lambda x: 160.0, lambda x: 130.0])
        (r,) = lcm.speed_change([self.fast, fast2], [self.slow, slow2])
        self.assertEqual(r["phases"], [0, 1])
        f, s = r["fast"], r["slow"]
        self.assertEqual((f["replicates"], s["replicates"]), (2, 2))
        for got, want in zip(f["phase_normals"] + s["phase_normals"], [190, 110, 170, 120]):
            self.assertAlmostEqual(got, want, places=9)
        self.assertAlmostEqual(f["normal"], 150.0, places=9)
        self.assertAlmostEqual(s["normal"], 145.0, places=9)
        # Each run 10 kN from its phase's mean: scatter 4 x 100 over 2 (phases) x 1 degrees of freedom
        # = 200, over 4 runs: the lattice mean's error sqrt(50) at both speeds.
        self.assertAlmostEqual(f["replicate_se"], math.sqrt(50.0), places=9)
        self.assertAlmostEqual(s["replicate_se"], math.sqrt(50.0), places=9)
        self.assertAlmostEqual(r["normal_change_replicate_se"],
                               (145.0 / 150.0) * math.hypot(math.sqrt(50.0) / 150.0, math.sqrt(50.0) / 145.0),
                               places=9)
        self.assertTrue(math.isnan(lcm.speed_change(self.fast, self.slow)[0]["normal_change_replicate_se"]))
        shutil.rmtree(os.path.join(slow2, "p7-y1"))
        (r,) = lcm.speed_change([self.fast, fast2], [self.slow, slow2])
        self.assertEqual(r["phases"], [0])
        self.assertAlmostEqual(r["slow"]["normal"], 170.0, places=9)
        with self.assertRaisesRegex(ValueError, "at different speeds"):
            lcm.speed_change([self.fast, self.slow], [slow2])

    def test_a_folders_draws_are_replicates_as_other_folders_are(self):
        fast2 = os.path.join(self.root, "fast2")
        self.sweep(fast2, 5.0, None, [lambda x: 180.0, lambda x: 120.0])
        (by_folders,) = lcm.speed_change([self.fast, fast2], self.slow)
        self.sweep(self.fast, 5.0, None, [lambda x: 180.0, lambda x: 120.0], draw=1)  # fast2's runs as fast's draw 1
        (by_draws,) = lcm.speed_change(self.fast, self.slow)
        self.assertEqual((by_draws["fast"]["replicates"], by_draws["phases"]), (2, [0, 1]))
        for key in ("normal", "se", "replicate_se"):
            self.assertAlmostEqual(by_draws["fast"][key], by_folders["fast"][key], places=9)
        self.assertAlmostEqual(by_draws["fast"]["replicate_se"], math.sqrt(50.0), places=9)
        # A draw without phase 0's run leaves only phase 1 to compare; without any, one replicate.
        shutil.rmtree(os.path.join(self.fast, "p7-d1"))
        self.assertEqual(lcm.speed_change(self.fast, self.slow)[0]["phases"], [1])
        shutil.rmtree(os.path.join(self.fast, "p7-y1-d1"))
        (r,) = lcm.speed_change(self.fast, self.slow)
        self.assertEqual((r["fast"]["replicates"], r["phases"]), (1, [0, 1]))
        empty = os.path.join(self.root, "empty")
        os.makedirs(empty)
        with self.assertRaisesRegex(ValueError, "no penetration and phase has a finished run in every one of"):
            lcm.speed_change(self.fast, empty)

    def test_a_run_short_of_the_window_is_refused(self):
        path = os.path.join(self.slow, "p7-y1", "lcm_Disc.csv")
        with open(path) as f:
            rows = f.read().splitlines()
        with open(path, "w") as f:
            f.write("\n".join(rows[:200]) + "\n")  # stopped before the window's end
        with self.assertRaisesRegex(ValueError, "p7-y1: the force history ends before"):
            lcm.speed_change(self.fast, self.slow)

    def test_the_command_checks_the_change(self):
        cmd = [sys.executable, os.path.join(HERE, "compare.py"), "--speed-change", self.fast, self.slow, "--within"]
        strict = subprocess.run(cmd + ["3"], capture_output=True, text=True)
        self.assertEqual(strict.returncode, 1, strict.stderr)
        self.assertIn("phase 0: normal 200.0 -> 180.0 kN (-10.0 %)", strict.stdout)
        self.assertIn("-3.3 +-", strict.stdout)
        self.assertIn("FAIL", strict.stdout)
        loose = subprocess.run(cmd + ["5"], capture_output=True, text=True)
        self.assertEqual(loose.returncode, 0, loose.stderr)
        self.assertIn("PASS", loose.stdout)

    def test_the_command_groups_the_sweeps_by_speed(self):
        fast2 = os.path.join(self.root, "fast2")
        self.sweep(fast2, 5.0, None, [lambda x: 180.0, lambda x: 120.0])
        cmd = [sys.executable, os.path.join(HERE, "compare.py"), "--speed-change"]
        out = subprocess.run(cmd + [self.slow, self.fast, fast2], capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("5 -> 2.5 m/s", out.stdout)
        self.assertIn("2 and 1 replicates", out.stdout)
        self.assertIn("phase 0: normal 190.0 (200.0, 180.0) -> 180.0 kN", out.stdout)
        self.assertNotIn("replicates' scatter", out.stdout)  # one replicate at 2.5 m/s: no scatter there
        one = subprocess.run(cmd + [self.fast, fast2], capture_output=True, text=True)
        self.assertEqual(one.returncode, 1)
        self.assertIn("needs sweeps at two speeds, not 5 m/s", one.stderr)


class StoppedRuns(unittest.TestCase):
    """A run stopped by a signal, with a stand-in for kerf that writes a checkpoint and exits 4 as
    kerf does on SIGTERM (docs/checkpoints.md), and records the options it was given."""
    def setUp(self):
        self.root = tempfile.mkdtemp()
        self.kerf = os.path.join(self.root, "kerf")
        with open(self.kerf, "w") as f:
            f.write("#!/bin/sh\nsleep 0.2\necho \"$@\" >> ../options.txt\nmkdir -p lcm.restart\n"
                    "touch lcm.restart/checkpoint-000000007.nc\nexit 4\n")
        os.chmod(self.kerf, 0o755)
        self.out = os.path.join(self.root, "s")

    def tearDown(self):
        shutil.rmtree(self.root)

    def sweep(self, *options):
        return subprocess.run([sys.executable, os.path.join(HERE, "lcm.py"), "--variant", "tiny", "--pen", "3",
                               "--no-plot", "--kerf", self.kerf, "--out", self.out, *options],
                              capture_output=True, text=True)

    def wall(self):
        with open(os.path.join(self.out, "p3", "wall_s.txt")) as f:
            return float(f.read())

    def test_a_stopped_run_keeps_its_wall_time_and_reuse_resumes_it(self):
        r = self.sweep()
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("p = 3 mm, phase 0 was stopped (kerf wrote", r.stderr)
        self.assertIn("lcm.restart/checkpoint-000000007.nc", r.stderr)
        self.assertIn("again with --reuse", r.stderr)
        first = self.wall()
        self.assertGreaterEqual(first, 0.2)
        r = self.sweep("--reuse")
        self.assertIn("resuming the stopped run", r.stdout)
        self.assertGreater(self.wall(), first + 0.15)  # the parts' wall times add up
        with open(os.path.join(self.out, "options.txt")) as f:
            self.assertEqual(f.read().split("\n")[:2], ["lcm.yaml --quiet --fresh", "lcm.yaml --quiet --restart"])

    def test_without_reuse_or_with_another_deck_the_run_starts_over(self):
        self.sweep()
        self.sweep()  # no --reuse
        self.sweep("--reuse", "--speed", "2.5")  # another deck: its checkpoint does not fit
        with open(os.path.join(self.out, "options.txt")) as f:
            self.assertEqual(f.read().split("\n")[:3], ["lcm.yaml --quiet --fresh"] * 3)


def write_exodus(path, x, y, z, u, damage):
    """A minimal Exodus file as Kerf writes one (64-bit offset NetCDF; two records, the second
    holding u, a 3 x n array, and damage) for crushed_zone.py."""
    import numpy as np
    import scipy.io
    f = scipy.io.netcdf_file(path, "w", version=2)
    f.createDimension("time_step", None)
    f.createDimension("num_nodes", len(x))
    f.createDimension("num_nod_var", 3)
    f.createDimension("num_elem_var", 1)
    f.createDimension("len_name", 33)
    f.createVariable("time_whole", "d", ("time_step",))[:] = [0.0, 1.0]
    for name, values in zip(("coordx", "coordy", "coordz"), (x, y, z)):
        f.createVariable(name, "d", ("num_nodes",))[:] = values
    def names(var, dim, labels):
        v = f.createVariable(var, "c", (dim, "len_name"))
        v[:] = np.array([list(l.ljust(33, "\0")) for l in labels], dtype="S1")
    names("name_nod_var", "num_nod_var", ["DisplacementX", "DisplacementY", "DisplacementZ"])
    names("name_elem_var", "num_elem_var", ["Damage"])
    for i in range(3):
        v = f.createVariable("vals_nod_var%d" % (i + 1), "d", ("time_step", "num_nodes"))
        v[0] = np.zeros(len(x))
        v[1] = u[i]
    v = f.createVariable("vals_elem_var1eb1", "d", ("time_step", "num_nodes"))
    v[0] = np.zeros(len(x))
    v[1] = damage
    f.close()


class CrushedZone(unittest.TestCase):
    """crushed_zone.py on a made-up cut: a 10 x 4 x 4 lattice, dx 10 mm, the tip 12.7 mm wide
    covering the two middle columns (y = +-5 mm)."""
    def setUp(self):
        import numpy as np
        self.root = tempfile.mkdtemp()
        dx = 0.01
        g = np.meshgrid(np.arange(10) * dx + dx / 2, np.arange(4) * dx - 0.015, -np.arange(4) * dx - dx / 2,
                        indexing="ij")
        x, y, z = (a.ravel() for a in g)
        under = np.abs(y) < 0.00635
        depth = -z
        u = np.zeros((3, len(x)))
        # Layer 1 under the tip: every point thrown 2 dx up; layer 2: those with x < 0.04 m (2 of
        # the 6 in the part read below, x in 0.02-0.08 m) carried 1.5 dx back; beside the tip
        # every point moves 3 dx and must not count.
        u[2, under & (depth < dx)] = 2 * dx
        u[0, under & (depth > dx) & (depth < 2 * dx) & (x < 0.04)] = -1.5 * dx
        u[1, ~under] = 3 * dx
        damage = np.where(under, np.clip(1.0 - (depth - dx / 2) / (4 * dx), 0, 1), 0.0)
        self.run = os.path.join(self.root, "p7")
        os.makedirs(self.run)
        write_exodus(os.path.join(self.run, "lcm.e"), x, y, z, u, damage)
        with open(os.path.join(self.run, "lcm.yaml"), "w") as f:
            f.write("  Rigid Bodies:\n    Disc:\n      Tip Width: 0.0127\n    Floor:\n")

    def tearDown(self):
        shutil.rmtree(self.root)

    def test_layers_under_the_tip_and_the_disturbed_depth(self):
        import crushed_zone
        rows, disturbed, dx = crushed_zone.crushed_zone(self.run, 0.2, 0.8)
        self.assertAlmostEqual(dx, 0.01)
        self.assertEqual([r[1] for r in rows], [12] * 4)  # x 0.025..0.075: 6 points, 2 columns
        for (depth, _, moved, damage), want in zip(rows, [(0.005, 1.0, 1.0), (0.015, 1 / 3, 0.75),
                                                          (0.025, 0.0, 0.5), (0.035, 0.0, 0.25)]):
            self.assertAlmostEqual(depth, want[0])
            self.assertAlmostEqual(moved, want[1])
            self.assertAlmostEqual(damage, want[2])
        self.assertAlmostEqual(disturbed, 0.01)  # the first layer's bottom: the second has 1/3 < 1/2

    def test_the_command_prints_each_run(self):
        r = subprocess.run([sys.executable, os.path.join(HERE, "crushed_zone.py"), "--from", "0.2", "--to", "0.8",
                            self.run], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("disturbed to 10.00 mm deep (dx 10.00 mm)", r.stdout)
        self.assertIn("depth  15.00 mm:   12 points,  33 % moved more than dx, mean damage 0.75", r.stdout)


@unittest.skipUnless(os.environ.get("KERF"), "KERF (the kerf binary) not set")
class TinySweep(unittest.TestCase):
    """lcm.py on the tiny variant at 3 mm and 10 m/s, each sweep into a folder under a fresh root."""
    def setUp(self):
        self.root = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.root)

    def sweep(self, out, *options):
        """Runs the tiny sweep into ROOT/out with these options; its stdout and its sweep.csv's text."""
        out = os.path.join(self.root, out)
        r = subprocess.run([sys.executable, os.path.join(HERE, "lcm.py"), "--variant", "tiny", "--pen", "3", "--speed",
                            "10", "--no-plot", "--kerf", os.environ["KERF"], "--out", out, *options],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(out, "sweep.csv")) as f:
            return r.stdout, f.read()

    def test_two_phases_on_two_jobs_then_reused(self):
        _, sweep = self.sweep("s", "--phases", "2", "--jobs", "2")
        self.assertTrue(os.path.exists(os.path.join(self.root, "s", "p3-y1", "lcm_Disc.csv")))
        row = next(csv.DictReader(sweep.splitlines()))
        phases = [float(x) for x in row["phase_normals_kN"].split()]
        self.assertEqual(len(phases), 2)
        self.assertAlmostEqual(float(row["normal_kN"]), sum(phases) / 2, delta=0.1)
        self.assertGreater(float(row["normal_se_kN"]), 0.0)
        said, again = self.sweep("s", "--phases", "2", "--jobs", "2", "--reuse")
        self.assertEqual(said.count("reusing the finished run"), 2)
        self.assertEqual(again, sweep)

    def test_a_run_to_the_blocks_end_stands_for_a_stopped_one(self):
        self.sweep("full")
        said, reused = self.sweep("full", "--stop-at", "0.5", "--reuse")
        self.assertIn("reusing the finished run", said)
        said, ran = self.sweep("stopped", "--stop-at", "0.5")
        self.assertNotIn("reusing", said)
        a, b = (next(csv.DictReader(text.splitlines())) for text in (reused, ran))
        for key in ("normal_kN", "normal_se_kN", "rolling_kN", "samples"):
            self.assertEqual(a[key], b[key], key)  # the same steps, so the same window, bit for bit

    def test_a_run_resumed_from_its_checkpoint_is_the_run_never_stopped(self):
        """The state a signal leaves, made without timing: the --stop-at 0.5 run with a checkpoint
        at its end (kerf writes one there with Restart on), stands for a run to the block's end
        stopped half-way; --reuse goes on from it to the end."""
        self.sweep("stopped", "--stop-at", "0.5")
        run = os.path.join(self.root, "stopped", "p3")
        with open(os.path.join(run, "lcm.yaml")) as f:
            deck = f.read()
        with open(os.path.join(run, "lcm.yaml"), "w") as f:
            f.write(deck.replace("\nPeridigm:\n", "\nPeridigm:\n  Restart: true\n", 1))
        subprocess.run([os.environ["KERF"], "lcm.yaml", "--quiet", "--fresh"], cwd=run, check=True)
        self.assertTrue(lcm.checkpoints(run))
        with open(os.path.join(run, "lcm.yaml"), "w") as f:
            f.write(deck)  # the deck lcm.py wrote, as a stopped run leaves it
        said, resumed = self.sweep("stopped", "--reuse")
        self.assertIn("resuming the stopped run", said)
        _, whole = self.sweep("whole")
        a, b = (next(csv.DictReader(text.splitlines())) for text in (resumed, whole))
        for key in ("normal_kN", "normal_se_kN", "rolling_kN", "side_kN", "samples"):
            self.assertEqual(a[key], b[key], key)
        with open(os.path.join(run, "lcm_Disc.csv")) as f, open(os.path.join(self.root, "whole", "p3", "lcm_Disc.csv")) as g:
            self.assertEqual(f.read(), g.read())

    def test_a_second_draw_runs_at_a_smaller_safety_factor_and_is_averaged(self):
        said, sweep = self.sweep("s", "--draws", "2", "--jobs", "2")
        with open(os.path.join(self.root, "s", "p3-d1", "lcm.yaml")) as f:
            second = f.read()
        with open(os.path.join(self.root, "s", "p3", "lcm.yaml")) as f:
            first = f.read()
        self.assertEqual(second, first.replace("Safety Factor: 0.7\n", "Safety Factor: 0.69\n"))
        self.assertNotEqual(second, first)
        means = [float(line.split("normal ")[1].split(" ")[0]) for line in said.splitlines()
                 if line.startswith("p = 3 mm, phase 0") and "normal" in line]
        self.assertEqual(len(means), 2)  # the two draws' lines
        self.assertIn("p = 3 mm, phase 0, draw 1: normal", said)
        row = next(csv.DictReader(sweep.splitlines()))
        self.assertEqual((row["phases"], row["draws"]), ("1", "2"))
        self.assertAlmostEqual(float(row["normal_kN"]), sum(means) / 2, delta=0.1)
        self.assertAlmostEqual(float(row["replicate_se_kN"]), abs(means[0] - means[1]) / 2, delta=0.1)


if __name__ == "__main__":
    unittest.main()

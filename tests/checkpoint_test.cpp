// The fingerprints that tie a checkpoint to its deck and mesh (src/solvers/checkpoint.hpp).
#include "solvers/checkpoint.hpp"

#include <gtest/gtest.h>

namespace {

Teuchos::ParameterList material(double bulk, bool reversed) {
  Teuchos::ParameterList m;
  if (reversed) {
    m.set("Density", 7800.0);
    m.set("Bulk Modulus", bulk);
  } else {
    m.set("Bulk Modulus", bulk);
    m.set("Density", 7800.0);
  }
  Teuchos::ParameterList top;
  top.sublist("Materials").sublist("Steel") = m;
  top.sublist("Solver").set("Final Time", 1.0);
  top.sublist("Solver").set("Initial Time", 0.0);
  return top;
}

}  // namespace

TEST(Checkpoint, Fnv1aKnownValues) {
  // The published FNV-1a 64-bit test vectors.
  EXPECT_EQ(kerf::fnv1a("", 0), 0xcbf29ce484222325ull);
  EXPECT_EQ(kerf::fnv1a("a", 1), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(kerf::fnv1a("foobar", 6), 0x85944171f73967e8ull);
  EXPECT_EQ(kerf::hex(0xaf63dc4c8601ec8cull), "af63dc4c8601ec8c");
}

TEST(Checkpoint, FingerprintIgnoresOrderButNotValues) {
  const auto a = kerf::fingerprint(material(130e9, false));
  EXPECT_EQ(a, kerf::fingerprint(material(130e9, true)));
  EXPECT_NE(a, kerf::fingerprint(material(131e9, false)));
  // The last bit of a value counts: fingerprints print 17 digits.
  EXPECT_NE(a, kerf::fingerprint(material(std::nextafter(130e9, 1e12), false)));
}

TEST(Checkpoint, SolverListFingerprintSkipsFinalTime) {
  Teuchos::ParameterList s1 = material(130e9, false).sublist("Solver"), s2 = s1;
  s2.set("Final Time", 2.0);
  EXPECT_NE(kerf::fingerprint(s1), kerf::fingerprint(s2));
  EXPECT_EQ(kerf::fingerprint(s1, {"Final Time"}), kerf::fingerprint(s2, {"Final Time"}));
  s2.set("Initial Time", 0.5);
  EXPECT_NE(kerf::fingerprint(s1, {"Final Time"}), kerf::fingerprint(s2, {"Final Time"}));
}

TEST(Checkpoint, MeshFingerprintSeesEveryPart) {
  kerf::PointCloud c;
  c.x = {0, 0, 0, 1, 0, 0};
  c.volume = {1, 1};
  c.block = {0, 0};
  c.id = {1, 2};
  const auto h = kerf::mesh_fingerprint(c);
  kerf::PointCloud d = c;
  d.x[3] = 1.0000000001;
  EXPECT_NE(h, kerf::mesh_fingerprint(d));
  d = c;
  d.volume[1] = 2;
  EXPECT_NE(h, kerf::mesh_fingerprint(d));
  d = c;
  d.block[1] = 1;
  EXPECT_NE(h, kerf::mesh_fingerprint(d));
  d = c;
  d.id = {2, 1};
  EXPECT_NE(h, kerf::mesh_fingerprint(d));
}

TEST(Checkpoint, MismatchNamesWhatDiffers) {
  kerf::RunIdentity id;
  id.sections = {{"Materials", 1}, {"Blocks", 2}};
  id.solver_lists = {7, 8};
  id.mesh = 3;
  id.points = 10;
  id.bonds = 100;
  kerf::CheckpointHeader h;
  h.format = kerf::kCheckpointFormat;
  h.identity = id;
  h.position.solver_index = 1;
  EXPECT_EQ(kerf::checkpoint_mismatch(h, id), "");
  kerf::CheckpointHeader other = h;
  other.format = 2;
  EXPECT_NE(kerf::checkpoint_mismatch(other, id).find("format version 2"), std::string::npos);
  other = h;
  other.identity.sections["Materials"] = 9;
  EXPECT_NE(kerf::checkpoint_mismatch(other, id).find("different deck: Materials differs"), std::string::npos);
  other = h;
  other.identity.mesh = 4;
  EXPECT_NE(kerf::checkpoint_mismatch(other, id).find("different mesh"), std::string::npos);
  other = h;
  other.identity.bonds = 99;
  EXPECT_NE(kerf::checkpoint_mismatch(other, id).find("neighbor lists differ"), std::string::npos);
  other = h;
  other.identity.solver_lists[0] = 6;
  EXPECT_NE(kerf::checkpoint_mismatch(other, id).find("solver list 1 differs"), std::string::npos);
  // A later list may differ (or be new) when the checkpoint is in an earlier one.
  other = h;
  other.position.solver_index = 0;
  other.identity.solver_lists[1] = 5;
  EXPECT_EQ(kerf::checkpoint_mismatch(other, id), "");
}

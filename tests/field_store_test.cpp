// FieldStore: declaration and flag merging, allocation, two-state fields, bond fields, errors.
#include "core/field_store.hpp"

#include <gtest/gtest.h>

using kerf::FieldSpec;
using kerf::FieldStore;

TEST(FieldStore, DeclareMergesFlags) {
  FieldStore f;
  f.declare({"Y", 3, false, false, false});
  f.declare({"Y", 3, true, false, false});   // someone reads ghosts
  f.declare({"Y", 3, false, true, false});   // someone writes ghosts
  f.declare({"Y", 3, false, false, false});  // a plain re-declaration clears nothing
  const FieldSpec& s = f.spec("Y");
  EXPECT_EQ(s.components, 3);
  EXPECT_TRUE(s.halo);
  EXPECT_TRUE(s.sum_ghosts);
  EXPECT_FALSE(s.two_state);
  f.declare({"Y", 3, false, false, true});
  EXPECT_TRUE(f.spec("Y").two_state);
  EXPECT_TRUE(f.has("Y"));
  EXPECT_FALSE(f.has("Z"));
  f.declare({"A", 1});
  EXPECT_EQ(f.names(), (std::vector<std::string>{"A", "Y"}));
}

TEST(FieldStore, ComponentMismatchIsAnError) {
  FieldStore f;
  f.declare({"U", 3});
  EXPECT_THROW(f.declare({"U", 1}), std::logic_error);
}

TEST(FieldStore, AllocationSizesAndZeroing) {
  FieldStore f;
  f.declare({"S", 1});
  f.declare({"V", 3, false, false, true});
  f.declare_bond_field("D");
  f.allocate(5);
  f.allocate_bonds(7);
  EXPECT_EQ(f.num_points(), 5u);
  // Memory: S 5 doubles, V 15 now + 15 old, D 7 floats.
  EXPECT_EQ(f.bytes(), (5 + 15 + 15) * sizeof(double) + 7 * sizeof(float));
  double* s = f.get("S");
  double* v = f.get("V");
  double* vo = f.get_old("V");
  float* d = f.bond("D");
  for (int i = 0; i < 5; ++i) EXPECT_EQ(s[i], 0.0);
  for (int i = 0; i < 15; ++i) EXPECT_EQ(v[i] + vo[i], 0.0);
  for (int b = 0; b < 7; ++b) EXPECT_EQ(d[b], 0.0f);
  // Every entry is addressable (ASan/valgrind would flag an overrun) and distinct.
  for (int i = 0; i < 15; ++i) v[i] = i;
  for (int i = 0; i < 5; ++i) s[i] = -i;
  EXPECT_EQ(v[14], 14.0);
  EXPECT_EQ(s[4], -4.0);
  EXPECT_NE(static_cast<void*>(v), static_cast<void*>(vo));
  // Re-allocation zeroes again.
  f.allocate(5);
  EXPECT_EQ(f.get("V")[14], 0.0);
  EXPECT_EQ(f.num_bond_fields(), 1u);
  EXPECT_TRUE(f.has_bond_field("D"));
  EXPECT_FALSE(f.has_bond_field("E"));
}

TEST(FieldStore, TwoStateCopy) {
  FieldStore f;
  f.declare({"T", 3, false, false, true});
  f.declare({"P", 1});
  f.allocate(2);
  double* now = f.get("T");
  double* old = f.get_old("T");
  for (int i = 0; i < 6; ++i) now[i] = 1.5 * (i + 1);
  EXPECT_EQ(old[5], 0.0);
  f.advance_state();
  for (int i = 0; i < 6; ++i) EXPECT_EQ(old[i], 1.5 * (i + 1));
  now[0] = -7.0;  // N+1 changes, N keeps the copy
  EXPECT_EQ(old[0], 1.5);
  EXPECT_EQ(f.get("T"), now);  // storage is stable across advance_state
  EXPECT_THROW(f.get_old("P"), std::logic_error);
}

TEST(FieldStore, ErrorsOnUndeclaredFields) {
  FieldStore f;
  f.declare({"A", 1});
  f.allocate(3);
  EXPECT_THROW(f.get("B"), std::logic_error);
  EXPECT_THROW(static_cast<const FieldStore&>(f).get("B"), std::logic_error);
  EXPECT_THROW(f.get_old("B"), std::logic_error);
  EXPECT_THROW(f.spec("B"), std::logic_error);
  EXPECT_THROW(f.bond("B"), std::logic_error);
  EXPECT_THROW(static_cast<const FieldStore&>(f).bond("B"), std::logic_error);
  try {
    f.get("Missing_Field");
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("Missing_Field"), std::string::npos);
  }
}

TEST(FieldStore, DeclaringAfterAllocationIsAnError) {
  FieldStore f;
  f.declare({"A", 1});
  f.declare_bond_field("D");
  f.allocate(4);
  f.allocate_bonds(2);
  EXPECT_THROW(f.declare({"New", 1}), std::logic_error);
  EXPECT_THROW(f.declare({"A", 1, false, false, true}), std::logic_error);  // two-state needs a second array
  EXPECT_NO_THROW(f.declare({"A", 1, true, false, false}));                // flags only: fine
  EXPECT_TRUE(f.spec("A").halo);
  EXPECT_THROW(f.declare_bond_field("E"), std::logic_error);
  EXPECT_NO_THROW(f.declare_bond_field("D"));
}

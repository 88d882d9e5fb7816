// FNV-1a, 64 bits, against the published test vectors.

#include "lookout/sim/fnv1a.hpp"

#include <gtest/gtest.h>

namespace lookout::sim {
namespace {

TEST(Fnv1a, KnownVectors) {
  // The FNV authors' vectors: no bytes give the offset basis; "a" and
  // "foobar" (FNV-1a 64).
  EXPECT_EQ(Fnv1a().value(), 0xcbf29ce484222325ull);
  EXPECT_EQ(Fnv1a().add("a").value(), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(Fnv1a().add("foobar").value(), 0x85944171f73967e8ull);
}

TEST(Fnv1a, BytesAddedInPiecesHashAsAtOnce) {
  EXPECT_EQ(Fnv1a().add("foo").add("bar").value(), Fnv1a().add("foobar").value());
  EXPECT_EQ(Fnv1a().add("foobar", 3).value(), Fnv1a().add("foo").value());
}

TEST(Fnv1a, HexIsSixteenLowerCaseDigits) {
  EXPECT_EQ(Fnv1a().hex(), "cbf29ce484222325");
  EXPECT_EQ(Fnv1a().add("a").hex(), "af63dc4c8601ec8c");
}

}  // namespace
}  // namespace lookout::sim

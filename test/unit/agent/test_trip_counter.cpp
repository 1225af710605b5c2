#include <gtest/gtest.h>

#include "../temp_dir.hpp"
#include "lost/agent/trip_counter.hpp"

using lost::agent::TripCounter;

TEST(TripCounter, ContinuesAfterARestart) {
  lost::test::TempDir dir;
  {
    TripCounter c(dir.path / "ant.trip");
    EXPECT_EQ(c.next(), 0u);
    c.advance();
    c.advance();
  }
  TripCounter again(dir.path / "ant.trip");
  EXPECT_EQ(again.next(), 2u);
  TripCounter memory;   // no file: from 0, nothing written
  memory.advance();
  EXPECT_EQ(memory.next(), 1u);
}

TEST(TripCounter, AFileWithoutAnIndexIsAnErrorNamingIt) {
  lost::test::TempDir dir;
  const auto p = dir.write("ant.trip", "twelve\n");
  try {
    TripCounter c(p);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("ant.trip"), std::string::npos);
  }
}

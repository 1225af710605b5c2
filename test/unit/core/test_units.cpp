#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "lost/core/units.hpp"

// The cases every tool's duration parser must answer alike (deploy/lost-team too).
TEST(Durations, TheSharedGrammar) {
  std::ifstream in(LOST_TEST_DATA "/durations.txt");
  ASSERT_TRUE(in) << "cannot read " LOST_TEST_DATA "/durations.txt";
  std::string line;
  int cases = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    ASSERT_NE(tab, std::string::npos) << line;
    const std::string text = line.substr(0, tab), want = line.substr(tab + 1);
    const auto got = lost::core::parse_duration(text);
    ++cases;
    if (want == "error") {
      EXPECT_FALSE(got) << "'" << text << "' should be refused";
      if (!got) {
        EXPECT_NE(got.error().message.find("bad duration '" + text + "'"), std::string::npos);
      }
    } else {
      ASSERT_TRUE(got) << "'" << text << "': " << got.error().message;
      EXPECT_NEAR(*got, std::stod(want), 1e-9) << text;
    }
  }
  EXPECT_GT(cases, 20);
}

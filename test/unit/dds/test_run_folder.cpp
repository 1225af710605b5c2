#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "lost/dds/run_folder.hpp"

using namespace lost;

namespace {
// A lost-team --out folder holding run.yaml with the given body.
struct RunFolder {
  explicit RunFolder(const std::string& body)
      : dir(std::filesystem::temp_directory_path() / ("lost-run-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                                      ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "run.yaml") << body;
  }
  ~RunFolder() { std::filesystem::remove_all(dir); }
  std::filesystem::path dir;
};
}  // namespace

TEST(RunFolder, ReadsTheTeamAndAListOfDiscoveryServers) {
  RunFolder run("domain: 101\nteam: alpha\nparticipant_profile: lost_participant_local\n"
                "discovery_server: '127.0.0.1:11811;127.0.0.1:11812'\n");
  dds::ParticipantConfig config;
  const auto why = dds::read_run_folder(run.dir, config);
  ASSERT_FALSE(why) << *why;
  EXPECT_EQ(config.domain, 101);
  EXPECT_EQ(config.team, "alpha");
  EXPECT_EQ(config.participant_profile, "lost_participant_local");
  EXPECT_EQ(config.discovery_server, "127.0.0.1:11811;127.0.0.1:11812");
}

TEST(RunFolder, AWrongDiscoveryServerNamesTheLineAndTheEntry) {
  RunFolder run("domain: 101\nteam: lost\ndiscovery_server: '127.0.0.1:11811;127.0.0.1'\n");
  dds::ParticipantConfig config;
  const auto why = dds::read_run_folder(run.dir, config);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("run.yaml:3: discovery_server entry 1 '127.0.0.1': expected IPV4:PORT"), std::string::npos) << *why;
  EXPECT_TRUE(config.discovery_server.empty());
}

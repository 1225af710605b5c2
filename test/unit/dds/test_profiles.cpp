#include <gtest/gtest.h>

#include "lost/dds/profiles.hpp"
#include "../temp_dir.hpp"

using lost::dds::check_profiles;

TEST(Profiles, TheProjectsFileHasEveryProfileTheToolsUse) {
  for (const char* p : {"lost_participant", "lost_participant_local", "lost_participant_local_multicast",
                        "lost_participant_local_static", "lost_participant_shm", "lost_participant_client", "lost_participant_local_client",
                        "ros2_participant", "ros2_participant_local"})
    EXPECT_FALSE(check_profiles(LOST_DDS_PROFILES, p)) << p;
}

TEST(Profiles, EachProblemIsOneLineNamingTheFile) {
  lost::test::TempDir tmp;
  const auto missing = check_profiles((tmp.path / "nope.xml").string(), "lost_participant");
  ASSERT_TRUE(missing);
  EXPECT_NE(missing->find("cannot open the QoS profiles file"), std::string::npos) << *missing;
  const auto broken = tmp.write("broken.xml", "<dds><profiles><participant profile_name=\"a\">\n</dds>");
  const auto bad = check_profiles(broken.string(), "a");
  ASSERT_TRUE(bad);
  EXPECT_NE(bad->find("is not valid XML (line"), std::string::npos) << *bad;
  EXPECT_EQ(bad->find('\n'), std::string::npos);
  const auto misspelt = check_profiles(LOST_DDS_PROFILES, "lost_participant_locl");
  ASSERT_TRUE(misspelt);
  EXPECT_NE(misspelt->find("no participant profile 'lost_participant_locl'"), std::string::npos);
  EXPECT_NE(misspelt->find("lost_participant_local, "), std::string::npos) << *misspelt;   // the ones it has
  EXPECT_FALSE(check_profiles("", "anything"));   // no file: Fast DDS's own lookup, not checked here
}

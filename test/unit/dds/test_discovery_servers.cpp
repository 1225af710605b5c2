#include <gtest/gtest.h>

#include "lost/dds/discovery_servers.hpp"

using namespace lost;

namespace {
std::vector<unsigned> ids(const std::vector<dds::DiscoveryServer>& servers) {
  std::vector<unsigned> out;
  for (const auto& s : servers) out.push_back(s.id);
  return out;
}
}  // namespace

TEST(DiscoveryServers, OneAddressIsServerZero) {
  const auto s = dds::parse_discovery_servers("192.168.1.10:11811");
  ASSERT_TRUE(s) << s.error().message;
  ASSERT_EQ(s->size(), 1u);
  EXPECT_EQ((*s)[0].id, 0u);
  EXPECT_EQ((*s)[0].ipv4, "192.168.1.10");
  EXPECT_EQ((*s)[0].port, 11811);
}

TEST(DiscoveryServers, APositionInTheListIsTheServersIdAndEmptyPositionsAreSkipped) {
  const auto one = dds::parse_discovery_servers(";;10.0.0.7:11813");
  ASSERT_TRUE(one) << one.error().message;
  EXPECT_EQ(ids(*one), (std::vector<unsigned>{2}));
  EXPECT_EQ((*one)[0].port, 11813);
  const auto both = dds::parse_discovery_servers("10.0.0.5:11811;10.0.0.6:11812;");
  ASSERT_TRUE(both) << both.error().message;
  EXPECT_EQ(ids(*both), (std::vector<unsigned>{0, 1}));
  EXPECT_EQ((*both)[1].ipv4, "10.0.0.6");
}

TEST(DiscoveryServers, AWrongEntryIsAnErrorNamingItsPosition) {
  struct Case {
    std::string text, says;
  };
  for (const auto& c : {Case{"10.0.0.5", "entry 0 '10.0.0.5': expected IPV4:PORT"},
                        Case{"10.0.0.5:11811;robot.local:11811", "entry 1 'robot.local:11811': not an IPv4 address"},
                        Case{"10.0.0.5:0", "the port must be 1 to 65535"},
                        Case{"10.0.0.5:65536", "the port must be 1 to 65535"},
                        Case{"10.0.0.5:118x1", "the port must be 1 to 65535"},
                        Case{"10.0.0.5:", "the port must be 1 to 65535"},
                        Case{"10.0.0.256:11811", "not an IPv4 address"},
                        Case{";;:11811", "entry 2"}}) {
    const auto s = dds::parse_discovery_servers(c.text);
    ASSERT_FALSE(s) << c.text;
    EXPECT_EQ(s.error().code, dds::DiscoveryServerError::bad_entry) << c.text;
    EXPECT_NE(s.error().message.find(c.says), std::string::npos) << s.error().message;
  }
}

TEST(DiscoveryServers, AListOfNoServerOrTooManyPositionsIsRefused) {
  for (const char* none : {"", ";", ";;;"}) {
    const auto s = dds::parse_discovery_servers(none);
    ASSERT_FALSE(s) << none;
    EXPECT_EQ(s.error().code, dds::DiscoveryServerError::empty) << none;
  }
  const auto last = dds::parse_discovery_servers(std::string(dds::kMaxDiscoveryServers - 1, ';') + "10.0.0.5:11811");
  ASSERT_TRUE(last) << last.error().message;
  EXPECT_EQ(ids(*last), (std::vector<unsigned>{255}));
  const auto beyond = dds::parse_discovery_servers(std::string(dds::kMaxDiscoveryServers, ';') + "10.0.0.5:11811");
  ASSERT_FALSE(beyond);
  EXPECT_EQ(beyond.error().code, dds::DiscoveryServerError::too_many);
}

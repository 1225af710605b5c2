#include <gtest/gtest.h>

#include "lost/dds/interfaces.hpp"

using namespace lost;

namespace {
// A robot with Wi-Fi (two addresses), Ethernet and a cable left down.
const std::vector<dds::HostInterface> kRobot = {
    {"lo", "127.0.0.1", true},        {"wlan0", "192.168.1.5", true}, {"wlan0", "10.8.0.5", true},
    {"eth0", "172.16.0.9", true},     {"eth1", "172.17.0.1", false},
};
}  // namespace

TEST(InterfaceWhitelist, ANameGivesEveryAddressOfThatInterface) {
  const auto w = dds::interface_whitelist({"wlan0"}, kRobot);
  ASSERT_TRUE(w) << w.error().message;
  EXPECT_EQ(*w, (std::vector<std::string>{"192.168.1.5", "10.8.0.5"}));
}

TEST(InterfaceWhitelist, AnAddressGivesItselfAndNamesAndAddressesMixWithoutDuplicates) {
  const auto w = dds::interface_whitelist({"172.16.0.9", "lo", "127.0.0.1", "wlan0", "10.8.0.5"}, kRobot);
  ASSERT_TRUE(w) << w.error().message;
  EXPECT_EQ(*w, (std::vector<std::string>{"172.16.0.9", "127.0.0.1", "192.168.1.5", "10.8.0.5"}));
}

TEST(InterfaceWhitelist, WhatTheHostLacksOrHasDownIsAnErrorNamingTheEntry) {
  struct Case {
    std::string entry;
    dds::InterfaceError code;
    std::string says;
  };
  for (const auto& c : {Case{"wlan9", dds::InterfaceError::unknown, "'wlan9' is no interface of this host"},
                        Case{"192.168.1.6", dds::InterfaceError::unknown, "'192.168.1.6' is not an IPv4 address"},
                        Case{"eth1", dds::InterfaceError::down, "interface 'eth1' is down"},
                        Case{"172.17.0.1", dds::InterfaceError::down, "on eth1, which is down"},
                        Case{"", dds::InterfaceError::empty, "empty"}}) {
    const auto w = dds::interface_whitelist({"lo", c.entry}, kRobot);
    ASSERT_FALSE(w) << c.entry;
    EXPECT_EQ(w.error().code, c.code) << c.entry;
    EXPECT_NE(w.error().message.find(c.says), std::string::npos) << w.error().message;
  }
  // The host's interfaces are listed, so the user sees what to write instead.
  const auto w = dds::interface_whitelist({"wlan9"}, kRobot);
  EXPECT_NE(w.error().message.find("lo, wlan0, eth0, eth1"), std::string::npos) << w.error().message;
}

TEST(InterfaceWhitelist, ConfigEntriesAreNamesOrDottedAddresses) {
  for (const char* ok : {"wlan0", "enp3s0f1", "br-lan", "wlan0.100", "192.168.1.5", "lo"}) EXPECT_TRUE(dds::is_interface_entry(ok)) << ok;
  for (const char* bad : {"", "a very long name!", "eth0/1", "a b", "sixteen-chars-xx", "eth0:1"})
    EXPECT_FALSE(dds::is_interface_entry(bad)) << bad;
}

TEST(InterfaceWhitelist, ThisHostHasLoopback) {
  const auto host = dds::host_ipv4_interfaces();
  const auto w = dds::interface_whitelist({"lo"}, host);
  ASSERT_TRUE(w) << w.error().message;
  EXPECT_EQ(*w, (std::vector<std::string>{"127.0.0.1"}));
}

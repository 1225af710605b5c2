// DDS Security end to end in one process: a keystore made by deploy/lost-keys,
// participants from its enclaves, and what the governance and the grants
// enforce (Fast DDS's builtin plugins, not our code). Domains 90-93.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include "../unit/temp_dir.hpp"
#include "lost/dds/convert.hpp"
#include "lost/dds/profiles.hpp"
#include "lost/dds/security.hpp"
#include "lost/dds/team_participant.hpp"

using namespace lost;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

void run(const std::string& command) { ASSERT_EQ(std::system(command.c_str()), 0) << command; }

// One keystore for every test here: two robots, a monitor and an operator of team sec-team.
struct Keystore {
  lost::test::TempDir dir;
  fs::path path;
  Keystore() : path(dir.path / "keys") {
    const std::string keys = std::string(LOST_KEYS) + " ";
    run(keys + "init " + path.string() + " --team sec-team --domains 90-93 > /dev/null");
    for (const char* robot : {"ant", "bug"}) run(keys + "add " + path.string() + " " + robot + " --role robot > /dev/null");
    run(keys + "add " + path.string() + " monitor --role monitor > /dev/null");
    run(keys + "add " + path.string() + " operator --role operator > /dev/null");
  }
  fs::path enclave(const char* name) const { return dds::enclave_dir(path, name); }
};
const Keystore& keystore() {
  static const Keystore k;
  return k;
}

dds::ParticipantConfig config(int domain, const fs::path& enclave) {
  dds::ParticipantConfig c{domain, "sec-team", LOST_DDS_PROFILES, "lost_participant_local", "test", {}, {}};
  c.security_enclave = enclave;
  return c;
}
dds::Endpoints trail_writer() { dds::Endpoints e; e.trail_writer = true; return e; }
dds::Endpoints trail_reader() { dds::Endpoints e; e.trail_reader = true; return e; }

bool until(std::chrono::milliseconds limit, const std::function<bool()>& done) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(20ms);
  }
  return done();
}

// Sends ant's trail until the reader takes one, or the limit passes.
bool delivered(dds::TeamParticipant& writer, dds::TeamParticipant& reader, std::chrono::seconds limit) {
  const core::TrailPacket sent{"ant", 1, 10.0, {{"home", {0.0, 0.0}}}, {{"home", {1.0, 2.0}, 3.0, 10.0}}};
  msg::TrailMsg got;
  return until(limit, [&] {
    writer.write(dds::to_msg(sent));
    reader.wait(50ms);
    return reader.take(got) && got.robot() == "ant";
  });
}

// A copy of an enclave to spoil.
fs::path copy_enclave(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const auto& f : fs::directory_iterator(from)) fs::copy_file(f.path(), to / f.path().filename());
  return to;
}

}  // namespace

TEST(Security, TheKeystoreToolMakesWholeValidEnclavesWithPrivateKeys) {
  for (const char* name : {"ant", "bug", "monitor", "operator"}) {
    const auto dir = keystore().enclave(name);
    EXPECT_FALSE(dds::check_enclave(dir)) << *dds::check_enclave(dir);
    EXPECT_EQ(fs::status(dir / "key.pem").permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write)
        << name << "'s key is its owner's alone";
  }
  EXPECT_EQ(fs::status(keystore().path / "private" / "identity_ca.key.pem").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
}

TEST(Security, TwoRobotsOfTheTeamShareTrails) {
  dds::TeamParticipant ant(config(90, keystore().enclave("ant")), trail_writer());
  dds::TeamParticipant bug(config(90, keystore().enclave("bug")), trail_reader());
  ASSERT_TRUE(until(15s, [&] { return ant.matched_trail_readers() > 0 && bug.matched_trail_writers() > 0; }))
      << "authentication and access control let two robots match";
  EXPECT_TRUE(delivered(ant, bug, 10s));
}

TEST(Security, AParticipantWithoutKeysIsNotEvenDiscovered) {
  dds::TeamParticipant ant(config(91, keystore().enclave("ant")), trail_writer());
  dds::TeamParticipant intruder(config(91, {}), trail_reader());   // same domain, team and profile; no enclave
  dds::TeamParticipant bug(config(91, keystore().enclave("bug")), trail_reader());
  ASSERT_TRUE(until(15s, [&] { return bug.matched_trail_writers() > 0; }));
  EXPECT_TRUE(delivered(ant, bug, 10s));
  std::this_thread::sleep_for(2s);
  EXPECT_EQ(intruder.matched_trail_writers(), 0);
  msg::TrailMsg m;
  EXPECT_FALSE(intruder.take(m)) << "the intruder read a trail";
  EXPECT_EQ(ant.matched_trail_readers(), 1) << "bug alone";
}

TEST(Security, AnIdentityOfAnotherKeystoreIsNotDiscovered) {
  lost::test::TempDir other;
  run(std::string(LOST_KEYS) + " init " + (other.path / "k").string() + " --team sec-team --domains 90-93 > /dev/null");
  run(std::string(LOST_KEYS) + " add " + (other.path / "k").string() + " eve --role robot > /dev/null");
  dds::TeamParticipant ant(config(92, keystore().enclave("ant")), trail_writer());
  dds::TeamParticipant eve(config(92, dds::enclave_dir(other.path / "k", "eve")), trail_reader());
  std::this_thread::sleep_for(4s);
  EXPECT_EQ(eve.matched_trail_writers(), 0);
  EXPECT_EQ(ant.matched_trail_readers(), 0);
}

TEST(Security, TheGrantsAreEnforcedByTheLibrary) {
  // The monitor publishes nothing; an operator sends Events but no trail; a robot sends no Event.
  EXPECT_THROW(dds::TeamParticipant(config(93, keystore().enclave("monitor")), trail_writer()), std::runtime_error);
  EXPECT_THROW(dds::TeamParticipant(config(93, keystore().enclave("operator")), trail_writer()), std::runtime_error);
  dds::Endpoints event_writer;
  event_writer.event_writer = true;
  EXPECT_THROW(dds::TeamParticipant(config(93, keystore().enclave("ant")), event_writer), std::runtime_error);
  EXPECT_NO_THROW(dds::TeamParticipant(config(93, keystore().enclave("operator")), event_writer));
  dds::Endpoints everything;
  everything.trail_reader = everything.trip_reader = everything.status_reader = everything.event_reader = true;
  EXPECT_NO_THROW(dds::TeamParticipant(config(93, keystore().enclave("monitor")), everything));
  // A domain outside the keystore's 90-93 is not granted.
  EXPECT_THROW(dds::TeamParticipant(config(94, keystore().enclave("ant")), trail_writer()), std::runtime_error);
}

TEST(Security, ABadEnclaveIsOneLineNamingTheFileAndTheReason) {
  lost::test::TempDir work;
  const auto reason = [](const fs::path& dir) { return dds::check_enclave(dir).value_or("(accepted)"); };
  EXPECT_NE(reason(work.path / "nowhere").find("no such enclave"), std::string::npos);

  const auto missing = copy_enclave(keystore().enclave("ant"), work.path / "missing");
  fs::remove(missing / "key.pem");
  EXPECT_EQ(reason(missing), (missing / "key.pem").string() + ": missing");

  const auto tampered = copy_enclave(keystore().enclave("ant"), work.path / "tampered");
  {
    std::ifstream in(tampered / "permissions.p7s");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("<topic>lost/trail</topic>"), 25, "<topic>lost/event</topic>");   // a robot grants itself Events
    std::ofstream(tampered / "permissions.p7s") << text;
  }
  EXPECT_NE(reason(tampered).find("permissions.p7s: its signature is not the permissions CA's"), std::string::npos)
      << reason(tampered);

  const auto foreign = copy_enclave(keystore().enclave("ant"), work.path / "foreign");
  run(std::string(LOST_KEYS) + " init " + (work.path / "other").string() + " > /dev/null");
  run(std::string(LOST_KEYS) + " add " + (work.path / "other").string() + " ant --role robot > /dev/null");
  for (const char* f : {"cert.pem", "key.pem"})
    fs::copy_file(dds::enclave_dir(work.path / "other", "ant") / f, foreign / f, fs::copy_options::overwrite_existing);
  EXPECT_NE(reason(foreign).find("cert.pem: not signed by the identity CA"), std::string::npos) << reason(foreign);

  const auto wrong_key = copy_enclave(keystore().enclave("ant"), work.path / "wrong_key");
  fs::copy_file(keystore().enclave("bug") / "key.pem", wrong_key / "key.pem", fs::copy_options::overwrite_existing);
  EXPECT_NE(reason(wrong_key).find("key.pem: not the key of cert.pem"), std::string::npos) << reason(wrong_key);

  // An identity that expired in 2020, signed by the right CA (openssl ca sets the dates).
  const auto expired = copy_enclave(keystore().enclave("ant"), work.path / "expired");
  const auto ca = work.path / "ca";
  fs::create_directories(ca);
  std::ofstream(ca / "index.txt").close();
  std::ofstream(ca / "serial") << "01\n";
  std::ofstream(ca / "ca.cnf") << "[ca]\ndefault_ca = x\n[x]\ndatabase = " << (ca / "index.txt").string()
                               << "\nnew_certs_dir = " << ca.string() << "\nserial = " << (ca / "serial").string()
                               << "\ndefault_md = sha256\npolicy = any\n[any]\ncommonName = supplied\n";
  run("cd " + ca.string() + " && openssl req -new -key " + (expired / "key.pem").string() +
      " -subj /CN=ant -out ant.csr && openssl ca -batch -config ca.cnf -in ant.csr -out " + (expired / "cert.pem").string() +
      " -startdate 20200101000000Z -enddate 20200102000000Z -keyfile " +
      (keystore().path / "private" / "identity_ca.key.pem").string() + " -cert " +
      (keystore().path / "public" / "identity_ca.cert.pem").string() + " > /dev/null 2>&1");
  EXPECT_NE(reason(expired).find("cert.pem: expired on Jan  2 00:00:00 2020 GMT"), std::string::npos) << reason(expired);

  // The participant refuses it with the same line, as a ConfigError (exit 2 in every tool).
  try {
    dds::TeamParticipant p(config(93, expired), trail_writer());
    FAIL() << "an expired identity was accepted";
  } catch (const dds::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), reason(expired));
  }
}

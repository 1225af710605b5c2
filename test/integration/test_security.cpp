// DDS Security end to end in one process: a keystore made by deploy/lost-keys,
// participants from its enclaves, and what the governance and the grants
// enforce (Fast DDS's builtin plugins, not our code). Domains 90-95.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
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
#include "lost/msg/lostPubSubTypes.h"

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
    run(keys + "init " + path.string() + " --team sec-team --domains 90-95 > /dev/null");
    for (const char* robot : {"ant", "bug"}) run(keys + "add " + path.string() + " " + robot + " --role robot > /dev/null");
    run(keys + "add " + path.string() + " monitor --role monitor > /dev/null");
    run(keys + "add " + path.string() + " operator --role operator > /dev/null");
  }
  fs::path enclave(const char* name) const { return lost::dds::enclave_dir(path, name); }
};
const Keystore& keystore() {
  static const Keystore k;
  return k;
}

// A participant publishing as its enclave's name (as every tool does), or as intruder without one.
lost::dds::ParticipantConfig config(int domain, const fs::path& enclave) {
  const std::string name = enclave.empty() ? "intruder" : enclave.filename().string();
  lost::dds::ParticipantConfig c{domain, "sec-team", LOST_DDS_PROFILES, "lost_participant_local", name, {}, {}};
  c.security_enclave = enclave;
  return c;
}
lost::dds::Endpoints trail_writer() { lost::dds::Endpoints e; e.trail_writer = true; return e; }
lost::dds::Endpoints trail_reader() { lost::dds::Endpoints e; e.trail_reader = true; return e; }

bool until(std::chrono::milliseconds limit, const std::function<bool()>& done) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(20ms);
  }
  return done();
}

// Sends ant's trail until the reader takes one, or the limit passes.
bool delivered(lost::dds::TeamParticipant& writer, lost::dds::TeamParticipant& reader, std::chrono::seconds limit) {
  const core::TrailPacket sent{"ant", 1, 10.0, {{"home", {0.0, 0.0}}}, {{"home", {1.0, 2.0}, 3.0, 10.0}}};
  msg::TrailMsg got;
  return until(limit, [&] {
    writer.write(lost::dds::to_msg(sent));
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
    EXPECT_FALSE(lost::dds::check_enclave(dir)) << *lost::dds::check_enclave(dir);
    EXPECT_EQ(fs::status(dir / "key.pem").permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write)
        << name << "'s key is its owner's alone";
  }
  EXPECT_EQ(fs::status(keystore().path / "private" / "identity_ca.key.pem").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
}

TEST(Security, TwoRobotsOfTheTeamShareTrails) {
  lost::dds::TeamParticipant ant(config(90, keystore().enclave("ant")), trail_writer());
  lost::dds::TeamParticipant bug(config(90, keystore().enclave("bug")), trail_reader());
  ASSERT_TRUE(until(15s, [&] { return ant.matched_trail_readers() > 0 && bug.matched_trail_writers() > 0; }))
      << "authentication and access control let two robots match";
  EXPECT_TRUE(delivered(ant, bug, 10s));
}

TEST(Security, AParticipantWithoutKeysIsNotEvenDiscovered) {
  lost::dds::TeamParticipant ant(config(91, keystore().enclave("ant")), trail_writer());
  lost::dds::Endpoints both;
  both.trail_reader = both.trail_writer = true;
  lost::dds::TeamParticipant intruder(config(91, {}), both);   // same domain, team and profile; no enclave
  lost::dds::TeamParticipant bug(config(91, keystore().enclave("bug")), trail_reader());
  ASSERT_TRUE(until(15s, [&] { return bug.matched_trail_writers() > 0; }));
  EXPECT_TRUE(delivered(ant, bug, 10s));
  std::this_thread::sleep_for(2s);
  EXPECT_EQ(intruder.matched_trail_writers(), 1) << "its own writer alone";
  msg::TrailMsg m;
  EXPECT_FALSE(intruder.take(m)) << "the intruder read a trail";
  EXPECT_EQ(ant.matched_trail_readers(), 1) << "bug alone";
  // What the intruder publishes reaches no member: bug matches ant's writer alone and takes nothing of its.
  EXPECT_EQ(intruder.matched_trail_readers(), 1) << "its own reader alone";
  EXPECT_EQ(bug.matched_trail_writers(), 1) << "ant alone";
  const core::TrailPacket forged{"mallory", 1, 10.0, {{"home", {0.0, 0.0}}}, {{"home", {1.0, 2.0}, 3.0, 10.0}}};
  for (int i = 0; i < 10; ++i) {
    intruder.write(lost::dds::to_msg(forged));
    std::this_thread::sleep_for(50ms);
  }
  while (bug.take(m)) EXPECT_NE(m.robot(), "mallory") << "the intruder's trail reached bug";
}

TEST(Security, AnIdentityOfAnotherKeystoreIsNotDiscovered) {
  lost::test::TempDir other;
  run(std::string(LOST_KEYS) + " init " + (other.path / "k").string() + " --team sec-team --domains 90-95 > /dev/null");
  run(std::string(LOST_KEYS) + " add " + (other.path / "k").string() + " eve --role robot > /dev/null");
  lost::dds::TeamParticipant ant(config(92, keystore().enclave("ant")), trail_writer());
  lost::dds::TeamParticipant eve(config(92, lost::dds::enclave_dir(other.path / "k", "eve")), trail_reader());
  std::this_thread::sleep_for(4s);
  EXPECT_EQ(eve.matched_trail_writers(), 0);
  EXPECT_EQ(ant.matched_trail_readers(), 0);
}

TEST(Security, TheGrantsAreEnforcedByTheLibrary) {
  // The monitor publishes nothing; an operator sends Events but no trail; a robot sends no Event.
  EXPECT_THROW(lost::dds::TeamParticipant(config(93, keystore().enclave("monitor")), trail_writer()), std::runtime_error);
  EXPECT_THROW(lost::dds::TeamParticipant(config(93, keystore().enclave("operator")), trail_writer()), std::runtime_error);
  lost::dds::Endpoints event_writer;
  event_writer.event_writer = true;
  EXPECT_THROW(lost::dds::TeamParticipant(config(93, keystore().enclave("ant")), event_writer), std::runtime_error);
  EXPECT_THROW(lost::dds::TeamParticipant(config(93, keystore().enclave("monitor")), event_writer), std::runtime_error);
  EXPECT_NO_THROW(lost::dds::TeamParticipant(config(93, keystore().enclave("operator")), event_writer));
  lost::dds::Endpoints everything;
  everything.trail_reader = everything.trip_reader = everything.status_reader = everything.event_reader = true;
  EXPECT_NO_THROW(lost::dds::TeamParticipant(config(93, keystore().enclave("monitor")), everything));
  // A domain outside the keystore's 90-95 is not granted.
  EXPECT_THROW(lost::dds::TeamParticipant(config(96, keystore().enclave("ant")), trail_writer()), std::runtime_error);
}

TEST(Security, StaticEndpointDiscoveryIsRefusedWithAClearReason) {
  // Static EDP describes every remote writer as publishing in TEAM/*, so who
  // wrote would rest on the sender's own word, not on the partition its
  // permissions grant: a secure participant must not be given it.
  auto c = config(93, keystore().enclave("ant"));
  c.participant_profile = "lost_participant_local_static";
  try {
    lost::dds::TeamParticipant ant(c, trail_writer());
    FAIL() << "a secure participant was created with static endpoint discovery";
  } catch (const lost::dds::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("lost_participant_local_static"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("DDS Security"), std::string::npos) << e.what();
  }
  // The same profile without keys is accepted: the refusal is for security alone.
  c.security_enclave.clear();
  c.name = "ant";
  EXPECT_NO_THROW(lost::dds::TeamParticipant(c, trail_writer()));
}

namespace {
namespace fdds = eprosima::fastdds::dds;
// Whether the library lets ant's identity create a trail writer in these
// partitions: Fast DDS itself, without TeamParticipant's own checks.
bool library_allows_writer(int domain, const fs::path& enclave, const std::vector<std::string>& partitions) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;   // the loopback-only profile, as every test's: nothing leaves the host
  if (factory->load_XML_profiles_file(LOST_DDS_PROFILES) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK ||
      factory->get_participant_qos_from_profile("lost_participant_local", qos) !=
          eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    return false;
  lost::dds::secure_participant(qos, enclave);
  fdds::DomainParticipant* p = factory->create_participant(domain, qos);
  if (p == nullptr) return false;
  fdds::TypeSupport type(new msg::TrailMsgPubSubType());
  type.register_type(p);
  fdds::PublisherQos pub_qos;
  for (const auto& name : partitions) pub_qos.partition().push_back(name.c_str());
  fdds::Publisher* pub = p->create_publisher(pub_qos);
  fdds::Topic* topic = p->create_topic("lost/trail", type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  const bool allowed = pub != nullptr && topic != nullptr && pub->create_datawriter(topic, fdds::DATAWRITER_QOS_DEFAULT) != nullptr;
  p->delete_contained_entities();
  factory->delete_participant(p);
  return allowed;
}
}  // namespace

TEST(Security, ARobotPublishesAsItselfAlone) {
  // The library: ant's grant allows ant's partition and nothing else.
  const std::string ant_p = "sec-team/" + lost::dds::member_tag("sec-team", "ant");
  const std::string bug_p = "sec-team/" + lost::dds::member_tag("sec-team", "bug");
  EXPECT_TRUE(library_allows_writer(94, keystore().enclave("ant"), {ant_p}));
  EXPECT_FALSE(library_allows_writer(94, keystore().enclave("ant"), {bug_p}));
  EXPECT_FALSE(library_allows_writer(94, keystore().enclave("ant"), {ant_p, bug_p}));
  EXPECT_FALSE(library_allows_writer(94, keystore().enclave("ant"), {"sec-team/*"}));
  // Our participant says so before the library would refuse without a reason.
  auto as_bug = config(94, keystore().enclave("ant"));
  as_bug.name = "bug";
  try {
    lost::dds::TeamParticipant p(as_bug, trail_writer());
    FAIL() << "ant's identity published as bug";
  } catch (const lost::dds::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("ant/cert.pem: not the identity of bug on team sec-team"),
              std::string::npos) << e.what();
  }
  // What ant writes reaches a reader as ant's, whatever its robot field says:
  // the agent and the monitor reject it as forged_sender (their tests).
  lost::dds::TeamParticipant ant(config(94, keystore().enclave("ant")), trail_writer());
  lost::dds::TeamParticipant bug(config(94, keystore().enclave("bug")), trail_reader());
  ASSERT_TRUE(until(15s, [&] { return bug.matched_trail_writers() > 0; }));
  const core::TrailPacket forged{"bug", 1, 10.0, {{"home", {0.0, 0.0}}}, {{"home", {1.0, 2.0}, 3.0, 10.0}}};
  msg::TrailMsg got;
  bool by_its_robot = true;
  ASSERT_TRUE(until(10s, [&] {
    ant.write(lost::dds::to_msg(forged));
    bug.wait(50ms);
    return bug.take(got, &by_its_robot);
  }));
  EXPECT_EQ(got.robot(), "bug");
  EXPECT_FALSE(by_its_robot) << "bug's trail from ant's writer";
  const core::TrailPacket own{"ant", 2, 11.0, {{"home", {0.0, 0.0}}}, {{"home", {1.0, 2.0}, 3.0, 11.0}}};
  ASSERT_TRUE(until(10s, [&] {
    ant.write(lost::dds::to_msg(own));
    bug.wait(50ms);
    return bug.take(got, &by_its_robot) && got.robot() == "ant";
  }));
  EXPECT_TRUE(by_its_robot);
}

TEST(Security, ARevokedRobotIsRefusedByTheTeam) {
  // Its own copy of the keystore: revoking changes every enclave.
  lost::test::TempDir work;
  const auto keys = work.path / "keys";
  const std::string tool = std::string(LOST_KEYS) + " ";
  run(tool + "init " + keys.string() + " --team sec-team --domains 95 > /dev/null");
  for (const char* robot : {"ant", "bug", "cat"}) run(tool + "add " + keys.string() + " " + robot + " --role robot > /dev/null");
  run(tool + "revoke " + keys.string() + " cat > /dev/null");
  const auto cat = lost::dds::enclave_dir(keys, "cat");
  EXPECT_NE(lost::dds::check_enclave(cat).value_or("").find("cat/cert.pem: revoked (identity_crl.pem)"), std::string::npos)
      << lost::dds::check_enclave(cat).value_or("(accepted)");
  EXPECT_FALSE(lost::dds::check_enclave(lost::dds::enclave_dir(keys, "bug"))) << "the CRL itself is valid";

  // cat's old enclave, without the CRL, still starts: the team refuses it in the handshake.
  fs::remove(cat / lost::dds::kEnclaveCrl);
  lost::dds::TeamParticipant cat_p(config(95, cat), trail_writer());
  lost::dds::TeamParticipant ant(config(95, lost::dds::enclave_dir(keys, "ant")), trail_writer());
  lost::dds::TeamParticipant bug(config(95, lost::dds::enclave_dir(keys, "bug")), trail_reader());
  ASSERT_TRUE(until(15s, [&] { return bug.matched_trail_writers() > 0; }));
  std::this_thread::sleep_for(3s);
  EXPECT_EQ(bug.matched_trail_writers(), 1) << "ant alone, not the revoked cat";
  EXPECT_EQ(cat_p.matched_trail_readers(), 0);

  // A new identity for cat (lost-keys add --replace) joins again.
  run(tool + "add " + keys.string() + " cat --role robot --replace > /dev/null");
  EXPECT_FALSE(lost::dds::check_enclave(cat)) << *lost::dds::check_enclave(cat);
  lost::dds::TeamParticipant new_cat(config(95, cat), trail_writer());
  EXPECT_TRUE(until(15s, [&] { return bug.matched_trail_writers() == 2; })) << "the renewed cat is a member";
}

TEST(Security, ABadEnclaveIsOneLineNamingTheFileAndTheReason) {
  lost::test::TempDir work;
  const auto reason = [](const fs::path& dir) { return lost::dds::check_enclave(dir).value_or("(accepted)"); };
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
    fs::copy_file(lost::dds::enclave_dir(work.path / "other", "ant") / f, foreign / f, fs::copy_options::overwrite_existing);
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
    lost::dds::TeamParticipant p(config(93, expired), trail_writer());
    FAIL() << "an expired identity was accepted";
  } catch (const lost::dds::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), reason(expired));
  }
}

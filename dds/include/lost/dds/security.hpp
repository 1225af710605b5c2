#pragma once
// DDS Security for a team participant, from one enclave of a lost-keys
// keystore (deploy/lost-keys): the builtin PKI-DH authentication,
// Access-Permissions access control and AES-GCM-GMAC cryptography of Fast
// DDS, set as participant properties from the enclave's files. The
// participant profiles stay in XML; only these properties come from here.
//
//   if (auto why = check_enclave(dir)) ...   // one line naming the file and the reason
//   secure_participant(qos, dir);            // before create_participant
//
// check_enclave() reads what Fast DDS would only reject without a reason: a
// file missing or unreadable, a certificate expired or not yet valid, an
// identity not signed by the keystore's identity CA or revoked by its CRL, a
// governance or permissions document whose S/MIME signature is not the
// permissions CA's.
#include <filesystem>
#include <optional>
#include <string>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace lost::dds {

// The files an enclave holds, by their SROS2 names.
inline constexpr const char* kEnclaveFiles[] = {"identity_ca.cert.pem", "cert.pem", "key.pem", "permissions_ca.cert.pem",
                                                "governance.p7s", "permissions.p7s"};

// The enclave of `name` in a keystore: KEYSTORE/enclaves/NAME.
std::filesystem::path enclave_dir(const std::filesystem::path& keystore, const std::string& name);

// An enclave may also hold identity_crl.pem, the identity CA's list of
// revoked certificates (lost-keys revoke): peers whose certificate it lists
// fail the handshake.
inline constexpr const char* kEnclaveCrl = "identity_crl.pem";

// Empty when the enclave is whole and valid now; else "FILE: REASON".
std::optional<std::string> check_enclave(const std::filesystem::path& dir);

// The common name of the enclave's identity (cert.pem): the one NAME its
// grant lets it publish as. Empty when unreadable; check_enclave() says why.
std::string enclave_identity(const std::filesystem::path& dir);

// Adds the security plugins' properties for the enclave to `qos`.
void secure_participant(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::filesystem::path& dir);

}  // namespace lost::dds

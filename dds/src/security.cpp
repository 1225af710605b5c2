#include "lost/dds/security.hpp"

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <openssl/bio.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <openssl/x509v3.h>
#include <unistd.h>

#include <memory>

namespace lost::dds {

namespace {
template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using X509Ptr = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using BioPtr = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using StorePtr = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreCtxPtr = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using CrlPtr = std::unique_ptr<X509_CRL, Deleter<X509_CRL, X509_CRL_free>>;

X509Ptr read_cert(const std::filesystem::path& file) {
  BioPtr bio(BIO_new_file(file.c_str(), "r"));
  return X509Ptr(bio ? PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr) : nullptr);
}

// "expired on ...", "not valid before ...", or nothing.
std::optional<std::string> validity(const X509* cert) {
  const auto when = [](const ASN1_TIME* t) {
    BioPtr out(BIO_new(BIO_s_mem()));
    ASN1_TIME_print(out.get(), t);
    char* text = nullptr;
    const long n = BIO_get_mem_data(out.get(), &text);
    return std::string(text, static_cast<std::size_t>(n));
  };
  if (X509_cmp_current_time(X509_get0_notAfter(cert)) <= 0) return "expired on " + when(X509_get0_notAfter(cert));
  if (X509_cmp_current_time(X509_get0_notBefore(cert)) >= 0) return "not valid before " + when(X509_get0_notBefore(cert));
  return std::nullopt;
}

StorePtr store_of(X509* ca) {
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  return store;
}

// A signed document's signature checked against the CA (S/MIME, the text inside).
std::optional<std::string> check_signed(const std::filesystem::path& file, X509* ca) {
  BioPtr in(BIO_new_file(file.c_str(), "r"));
  BIO* content = nullptr;
  Pkcs7Ptr p7(in ? SMIME_read_PKCS7(in.get(), &content) : nullptr);
  BioPtr content_owner(content);
  if (!p7) return "not an S/MIME signed document";
  StorePtr store = store_of(ca);
  BioPtr out(BIO_new(BIO_s_mem()));
  // The permissions CA signs; it need not carry an S/MIME purpose.
  X509_STORE_set_purpose(store.get(), X509_PURPOSE_ANY);
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1)
    return "its signature is not the permissions CA's (permissions_ca.cert.pem)";
  return std::nullopt;
}
}  // namespace

std::filesystem::path enclave_dir(const std::filesystem::path& keystore, const std::string& name) {
  return keystore / "enclaves" / name;
}

std::optional<std::string> check_enclave(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) return dir.string() + ": no such enclave (lost-keys add makes one)";
  for (const char* name : kEnclaveFiles) {
    const auto file = dir / name;
    if (!std::filesystem::exists(file)) return file.string() + ": missing";
    if (::access(file.c_str(), R_OK) != 0) return file.string() + ": cannot be read by this user";
  }
  X509Ptr identity_ca = read_cert(dir / "identity_ca.cert.pem");
  X509Ptr permissions_ca = read_cert(dir / "permissions_ca.cert.pem");
  X509Ptr cert = read_cert(dir / "cert.pem");
  for (const auto& [c, name] : {std::pair{identity_ca.get(), "identity_ca.cert.pem"},
                                {permissions_ca.get(), "permissions_ca.cert.pem"}, {cert.get(), "cert.pem"}}) {
    if (!c) return (dir / name).string() + ": not a PEM certificate";
    if (auto why = validity(c)) return (dir / name).string() + ": " + *why;
  }
  {
    StorePtr store = store_of(identity_ca.get());
    StoreCtxPtr ctx(X509_STORE_CTX_new());
    X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
    if (X509_verify_cert(ctx.get()) != 1)
      return (dir / "cert.pem").string() + ": not signed by the identity CA (identity_ca.cert.pem): " +
             X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get()));
  }
  {
    BioPtr bio(BIO_new_file((dir / "key.pem").c_str(), "r"));
    KeyPtr key(bio ? PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr) : nullptr);
    if (!key) return (dir / "key.pem").string() + ": not a PEM private key";
    if (X509_check_private_key(cert.get(), key.get()) != 1) return (dir / "key.pem").string() + ": not the key of cert.pem";
  }
  if (std::filesystem::exists(dir / kEnclaveCrl)) {
    BioPtr bio(BIO_new_file((dir / kEnclaveCrl).c_str(), "r"));
    CrlPtr crl(bio ? PEM_read_bio_X509_CRL(bio.get(), nullptr, nullptr, nullptr) : nullptr);
    if (!crl) return (dir / kEnclaveCrl).string() + ": not a PEM certificate revocation list";
    KeyPtr ca_key(X509_get_pubkey(identity_ca.get()));
    if (X509_CRL_verify(crl.get(), ca_key.get()) != 1)
      return (dir / kEnclaveCrl).string() + ": not signed by the identity CA (identity_ca.cert.pem)";
    if (const ASN1_TIME* next = X509_CRL_get0_nextUpdate(crl.get()); next && X509_cmp_current_time(next) <= 0)
      return (dir / kEnclaveCrl).string() + ": out of date (its next update has passed; lost-keys revoke writes a new one)";
    X509_REVOKED* entry = nullptr;
    if (X509_CRL_get0_by_cert(crl.get(), &entry, cert.get()) == 1)
      return (dir / "cert.pem").string() + ": revoked (" + kEnclaveCrl + ")";
  }
  for (const char* doc : {"governance.p7s", "permissions.p7s"})
    if (auto why = check_signed(dir / doc, permissions_ca.get())) return (dir / doc).string() + ": " + *why;
  return std::nullopt;
}

std::string enclave_identity(const std::filesystem::path& dir) {
  X509Ptr cert = read_cert(dir / "cert.pem");
  if (!cert) return {};
  char cn[64] = {};
  const int n = X509_NAME_get_text_by_NID(X509_get_subject_name(cert.get()), NID_commonName, cn, sizeof cn);
  return n > 0 ? std::string(cn, static_cast<std::size_t>(n)) : std::string();
}

void secure_participant(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::filesystem::path& dir) {
  const auto uri = [&](const char* name) { return "file://" + std::filesystem::absolute(dir / name).string(); };
  auto& props = qos.properties().properties();
  props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", uri("identity_ca.cert.pem"));
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri("cert.pem"));
  props.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", uri("key.pem"));
  props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri("permissions_ca.cert.pem"));
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.governance", uri("governance.p7s"));
  props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions", uri("permissions.p7s"));
  if (std::filesystem::exists(dir / kEnclaveCrl))
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_crl", uri(kEnclaveCrl));
  props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace lost::dds

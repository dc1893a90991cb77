// A session's TLS certificate (tls_certificate.h) with OpenSSL 3's EVP and X509 API.
#include "live/tls_certificate.h"

#include <openssl/bio.h>
#include <openssl/bn.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>

#include <array>
#include <functional>
#include <boost/asio/ip/address.hpp>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace irl::live {
namespace {

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Cert = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Extension = std::unique_ptr<X509_EXTENSION, Deleter<X509_EXTENSION, X509_EXTENSION_free>>;

/// What OpenSSL says went wrong last, for a message.
std::string openssl_error(const std::string& what) {
  std::string out = "irl live: " + what;
  if (const unsigned long e = ERR_get_error(); e != 0) {
    std::array<char, 256> text{};
    ERR_error_string_n(e, text.data(), text.size());
    out += std::string(": ") + text.data();
  }
  ERR_clear_error();
  return out;
}

void check(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error(openssl_error(what));
}

std::string pem_of(const std::function<int(BIO*)>& write) {
  Bio bio(BIO_new(BIO_s_mem()));
  check(bio && write(bio.get()) == 1, "cannot write PEM");
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::string fingerprint(X509* cert) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
  unsigned int n = 0;
  check(X509_digest(cert, EVP_sha256(), md.data(), &n) == 1, "cannot take the certificate's fingerprint");
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (unsigned int i = 0; i < n; ++i) {
    if (i) out += ':';
    out += kHex[md[i] >> 4];
    out += kHex[md[i] & 15];
  }
  return out;
}

std::string read_text(const std::filesystem::path& file, const char* what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("irl live: cannot read the " + std::string(what) + " " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

TlsCertificate self_signed_certificate(const std::vector<std::string>& hosts) {
  Key key(EVP_EC_gen("P-256"));
  check(key != nullptr, "cannot make a key");
  Cert cert(X509_new());
  check(cert != nullptr, "cannot make a certificate");
  check(X509_set_version(cert.get(), 2) == 1, "cannot set the certificate's version");
  std::array<unsigned char, 16> serial{};
  check(RAND_bytes(serial.data(), static_cast<int>(serial.size())) == 1, "no random serial number");
  serial[0] &= 0x7f;  // positive
  BIGNUM* bn = BN_bin2bn(serial.data(), static_cast<int>(serial.size()), nullptr);
  check(bn && BN_to_ASN1_INTEGER(bn, X509_get_serialNumber(cert.get())) != nullptr, "cannot set the serial number");
  BN_free(bn);
  X509_gmtime_adj(X509_getm_notBefore(cert.get()), -3600);
  X509_gmtime_adj(X509_getm_notAfter(cert.get()), 30L * 24 * 3600);
  X509_NAME* name = X509_get_subject_name(cert.get());
  check(X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_ASC,
                                   reinterpret_cast<const unsigned char*>("irl live"), -1, -1, 0) == 1,
        "cannot name the certificate");
  check(X509_set_issuer_name(cert.get(), name) == 1, "cannot set the issuer");
  check(X509_set_pubkey(cert.get(), key.get()) == 1, "cannot set the public key");

  std::string names;
  for (const std::string& host : hosts) {
    boost::system::error_code ec;
    boost::asio::ip::make_address(host, ec);
    if (!names.empty()) names += ',';
    names += (ec ? "DNS:" : "IP:") + host;
  }
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, cert.get(), cert.get(), nullptr, nullptr, 0);
  for (const auto& [nid, value] : {std::pair{NID_subject_alt_name, names},
                                   std::pair{NID_basic_constraints, std::string("critical,CA:FALSE")},
                                   std::pair{NID_ext_key_usage, std::string("serverAuth")}}) {
    if (value.empty()) continue;
    Extension ext(X509V3_EXT_conf_nid(nullptr, &ctx, nid, value.c_str()));
    check(ext && X509_add_ext(cert.get(), ext.get(), -1) == 1, "cannot add the extension " + value);
  }
  check(X509_sign(cert.get(), key.get(), EVP_sha256()) > 0, "cannot sign the certificate");

  TlsCertificate out;
  out.certificate_pem = pem_of([&](BIO* b) { return PEM_write_bio_X509(b, cert.get()); });
  out.key_pem = pem_of([&](BIO* b) {
    return PEM_write_bio_PrivateKey(b, key.get(), nullptr, nullptr, 0, nullptr, nullptr);
  });
  out.sha256 = fingerprint(cert.get());
  return out;
}

TlsCertificate read_certificate(const std::filesystem::path& cert_file, const std::filesystem::path& key_file) {
  TlsCertificate out;
  out.certificate_pem = read_text(cert_file, "certificate");
  out.key_pem = read_text(key_file, "key");
  Bio cert_bio(BIO_new_mem_buf(out.certificate_pem.data(), static_cast<int>(out.certificate_pem.size())));
  Cert cert(cert_bio ? PEM_read_bio_X509(cert_bio.get(), nullptr, nullptr, nullptr) : nullptr);
  if (!cert) throw std::runtime_error(openssl_error(cert_file.string() + ": not a PEM certificate"));
  Bio key_bio(BIO_new_mem_buf(out.key_pem.data(), static_cast<int>(out.key_pem.size())));
  Key key(key_bio ? PEM_read_bio_PrivateKey(key_bio.get(), nullptr, nullptr, nullptr) : nullptr);
  if (!key) throw std::runtime_error(openssl_error(key_file.string() + ": not a PEM private key (without a passphrase)"));
  if (X509_check_private_key(cert.get(), key.get()) != 1)
    throw std::runtime_error(openssl_error(key_file.string() + " is not the key of " + cert_file.string()));
  out.sha256 = fingerprint(cert.get());
  return out;
}

}  // namespace irl::live

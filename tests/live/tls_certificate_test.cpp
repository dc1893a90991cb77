// The live session's TLS identity (core/src/live/tls_certificate.h) and the server
// serving HTTPS only when given one: a self-signed certificate reads back with its
// fingerprint, a key that is not the certificate's or a file that is no PEM is refused
// by name, and a server with a certificate answers no plain HTTP request.
#include "live/tls_certificate.h"
#include "live/web_server.h"
#include "test_support.h"
#include "web_client.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>

namespace {

namespace fs = std::filesystem;
using irl::live::read_certificate;
using irl::live::self_signed_certificate;

void write_file(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::string refusal(const fs::path& cert, const fs::path& key) {
  try {
    read_certificate(cert, key);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(TlsCertificate, SelfSignedReadsBackWithItsFingerprint) {
  const auto a = self_signed_certificate({"192.0.2.7", "localhost", "::1"});
  EXPECT_NE(a.certificate_pem.find("-----BEGIN CERTIFICATE-----"), std::string::npos);
  EXPECT_NE(a.key_pem.find("-----BEGIN PRIVATE KEY-----"), std::string::npos);
  EXPECT_TRUE(std::regex_match(a.sha256, std::regex("([0-9A-F]{2}:){31}[0-9A-F]{2}"))) << a.sha256;
  const fs::path dir = irl::test::temp_dir("tls");
  write_file(dir / "cert.pem", a.certificate_pem);
  write_file(dir / "key.pem", a.key_pem);
  const auto back = read_certificate(dir / "cert.pem", dir / "key.pem");
  EXPECT_EQ(back.sha256, a.sha256);
  EXPECT_EQ(back.key_pem, a.key_pem);
  // Another certificate is another key and another fingerprint.
  const auto b = self_signed_certificate({"localhost"});
  EXPECT_NE(b.sha256, a.sha256);
  EXPECT_NE(b.key_pem, a.key_pem);
}

TEST(TlsCertificate, RefusesAKeyOfAnotherCertificateAndFilesThatAreNoPem) {
  const auto a = self_signed_certificate({"localhost"});
  const auto b = self_signed_certificate({"localhost"});
  const fs::path dir = irl::test::temp_dir("tls_refusals");
  write_file(dir / "a.pem", a.certificate_pem);
  write_file(dir / "b.key", b.key_pem);
  write_file(dir / "junk.pem", "not a certificate\n");
  EXPECT_NE(refusal(dir / "a.pem", dir / "b.key").find("b.key is not the key of"), std::string::npos)
      << refusal(dir / "a.pem", dir / "b.key");
  EXPECT_NE(refusal(dir / "junk.pem", dir / "b.key").find("junk.pem: not a PEM certificate"), std::string::npos);
  EXPECT_NE(refusal(dir / "a.pem", dir / "junk.pem").find("junk.pem: not a PEM private key"), std::string::npos);
  EXPECT_NE(refusal(dir / "none.pem", dir / "b.key").find("cannot read the certificate"), std::string::npos);
}

TEST(TlsCertificate, AServerWithACertificateAnswersNoPlainHttp) {
  const fs::path ui = irl::test::temp_dir("tls_ui");
  write_file(ui / "index.html", "<!doctype html>");
  const auto cert = self_signed_certificate({"127.0.0.1"});
  irl::live::WebServerOptions options;
  options.token = "0123456789abcdef0123456789abcdef";
  options.ui_dir = ui;
  options.tls_certificate_pem = cert.certificate_pem;
  options.tls_key_pem = cert.key_pem;
  irl::live::WebServer server(options, {});
  server.start();
  const auto reply = irl::live::test::request(server.port(), "/" + options.token + "/");
  EXPECT_EQ(reply.status, 0u);
  EXPECT_EQ(reply.body.find("<!doctype"), std::string::npos);
  EXPECT_NE(reply.error, "");
  // A certificate without its key is refused.
  options.tls_key_pem.clear();
  EXPECT_THROW(irl::live::WebServer(options, {}), std::runtime_error);
}

}  // namespace

// The TLS identity of a live session served to other machines (docs/live.md, "Over the
// network"): browsers give the microphone and the camera only to secure origins, so a
// page reached by another address than loopback is served over HTTPS. Either the
// person's own certificate and key (--cert, --key) or a self-signed certificate made at
// start for the addresses the server is reached by, whose fingerprint irl live prints so
// that the person can check the one the browser shows. OpenSSL (Debian's libssl).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace irl::live {

struct TlsCertificate {
  std::string certificate_pem;  ///< the certificate (chain), PEM
  std::string key_pem;          ///< its private key, PEM
  std::string sha256;           ///< the certificate's SHA-256 fingerprint, "AB:CD:..."
};

/// A new self-signed certificate (an EC P-256 key, valid from an hour ago for 30 days,
/// subject "irl live") whose subject alternative names are `hosts`: IP addresses (v4 or
/// v6) as IP names, anything else as DNS names. Throws std::runtime_error on an OpenSSL
/// failure.
TlsCertificate self_signed_certificate(const std::vector<std::string>& hosts);

/// Reads a PEM certificate (chain) and key and checks that they belong together; throws
/// std::runtime_error naming the file that cannot be read or parsed, or the mismatch.
TlsCertificate read_certificate(const std::filesystem::path& cert, const std::filesystem::path& key);

}  // namespace irl::live

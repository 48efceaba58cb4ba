// DdsSecurityFiles: the files of one DDS participant's identity and rules under DDS Security
// (OMG DDS Security 1.1, the builtin PKI-DH, Access-Permissions and AES-GCM-GMAC plugins of
// Fast DDS 2.9; docs/dds.md, "Security"): PEM certificates and key, and the governance and
// permissions documents signed (S/MIME) by the permissions CA — what scripts/make_dds_pki.sh
// writes into each role's folder. graspd names them one by one in dds.security; graspctl takes
// a role's folder (--security DIR). Paths are absolute once read. Lifecycle only: reading and
// checking the files may block; nothing here runs on a real-time path.
#pragma once

#include <optional>
#include <string>

namespace graspd::config {

struct DdsSecurityFiles {
  std::string identity_ca;     // the identity CA's certificate: whose participants are admitted
  std::string permissions_ca;  // the permissions CA's certificate: whose signature the documents carry
  std::string certificate;     // this participant's certificate, signed by the identity CA
  std::string private_key;     // its key: readable by its owner (and group), never by others
  std::string governance;      // the domain's rules, signed by the permissions CA
  std::string permissions;     // the grants of every role, signed by the permissions CA
  bool enabled() const { return !certificate.empty(); }
};

// The file names of a role's folder, as scripts/make_dds_pki.sh writes them.
inline constexpr const char* kIdentityCaFile = "identity_ca.pem";
inline constexpr const char* kPermissionsCaFile = "permissions_ca.pem";
inline constexpr const char* kCertificateFile = "cert.pem";
inline constexpr const char* kPrivateKeyFile = "key.pem";
inline constexpr const char* kGovernanceFile = "governance.p7s";
inline constexpr const char* kPermissionsFile = "permissions.p7s";

// The six files of a role's folder (not yet checked: securityFilesProblem says what is wrong).
DdsSecurityFiles securityFilesIn(const std::string& directory);

// What is wrong with one of the files: its key (`prefix.private_key`) and why.
struct SecurityFileProblem {
  std::string field, message;
  std::string text() const { return field + ": " + message; }
};

// None when every file is there and fit for use; otherwise the first problem, naming its key
// (prefix "dds.security" in graspd's configuration, "--security" for a folder):
//   a file that is missing or cannot be read; a certificate or document whose contents are not
//   what its key holds (PEM certificate, PEM private key, S/MIME signed document); a private key
//   that others than its owner and group may read.
std::optional<SecurityFileProblem> securityFilesProblem(const DdsSecurityFiles& files, const std::string& prefix);

}  // namespace graspd::config

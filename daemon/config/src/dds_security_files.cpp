// The files of a participant's DDS Security; see dds_security_files.hpp.
#include "config/dds_security_files.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <utility>
#include <vector>

namespace graspd::config {

namespace fs = std::filesystem;

DdsSecurityFiles securityFilesIn(const std::string& directory) {
  const fs::path d = fs::absolute(directory).lexically_normal();
  const auto in = [&](const char* name) { return (d / name).string(); };
  return {in(kIdentityCaFile), in(kPermissionsCaFile), in(kCertificateFile),
          in(kPrivateKeyFile), in(kGovernanceFile),    in(kPermissionsFile)};
}

namespace {

// What the first 64 kB of the file must contain to be what its key says (the plugins read the
// rest; this only catches a file given for another).
struct Expected {
  const char* key;
  const std::string* path;
  const char* marker;
  const char* what;
};

std::optional<SecurityFileProblem> problemWith(const Expected& e, const std::string& prefix) {
  const std::string field = prefix + "." + e.key;
  if (e.path->empty()) return SecurityFileProblem{field, "required once any file of DDS Security is given"};
  std::error_code ec;
  if (!fs::is_regular_file(*e.path, ec)) return SecurityFileProblem{field, "no file '" + *e.path + "'"};
  std::ifstream in(*e.path, std::ios::binary);
  if (!in) return SecurityFileProblem{field, "'" + *e.path + "' cannot be read (permissions?)"};
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.find(e.marker) == std::string::npos)
    return SecurityFileProblem{field, "'" + *e.path + "' is not " + e.what + " (no '" + e.marker + "' in it)"};
  return std::nullopt;
}

}  // namespace

std::optional<SecurityFileProblem> securityFilesProblem(const DdsSecurityFiles& f, const std::string& prefix) {
  const std::vector<Expected> files{
      {"identity_ca", &f.identity_ca, "-----BEGIN CERTIFICATE-----", "a PEM certificate"},
      {"permissions_ca", &f.permissions_ca, "-----BEGIN CERTIFICATE-----", "a PEM certificate"},
      {"certificate", &f.certificate, "-----BEGIN CERTIFICATE-----", "a PEM certificate"},
      {"private_key", &f.private_key, "PRIVATE KEY-----", "a PEM private key"},
      {"governance", &f.governance, "MIME-Version:", "an S/MIME signed document (openssl smime -sign)"},
      {"permissions", &f.permissions, "MIME-Version:", "an S/MIME signed document (openssl smime -sign)"},
  };
  for (const Expected& e : files)
    if (auto problem = problemWith(e, prefix)) return problem;
  struct stat st{};
  if (::stat(f.private_key.c_str(), &st) == 0 && (st.st_mode & S_IROTH) != 0)
    return SecurityFileProblem{prefix + ".private_key", "'" + f.private_key + "' may be read by every user (chmod o-r it): " +
                                                            "whoever reads it may act as this participant"};
  return std::nullopt;
}

}  // namespace graspd::config

#include "app/io/run_directory.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "app/io/atomic_file.h"
#include "app/io/content_hash.h"
#include "app/io/csv_cursor.h"
#include "app/io/version.h"

namespace teleopsim::app {
namespace {

namespace fs = std::filesystem;

constexpr const char* kManifest = "manifest.json";
// what a run writes: a directory holding one of these may be replaced by a new run
constexpr const char* kRunFiles[] = {"manifest.json", "summary.json", "config.resolved.toml"};

std::string Quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

// "dir" for "dir/", absolute, so its parent and name are well defined
fs::path Normal(const fs::path& dir) {
  fs::path p = fs::absolute(dir).lexically_normal();
  if (p.filename().empty())
    p = p.parent_path();
  return p;
}

std::string StagingPrefix(const fs::path& dir) {
  std::string prefix = dir.filename().string();
  prefix.insert(prefix.begin(), '.');  // appended piecewise: GCC 12's -Wrestrict misfires on a+b+c
  prefix.append(".partial-");
  return prefix;
}

// A process that exists and is not a zombie (a killed worker may wait unreaped in a container
// without an init that reaps).
bool Alive(long pid) {
  if (pid <= 0)
    return true;  // not a name this writer makes: leave it
  if (kill(static_cast<pid_t>(pid), 0) != 0)
    return errno == EPERM;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(stat, line);
  const std::size_t paren = line.rfind(')');
  return paren == std::string::npos || line.size() < paren + 3 || line[paren + 2] != 'Z';
}

// Staging siblings starting with `prefix` whose writer process is gone (killed with SIGKILL, or
// the machine died).
void RemoveAbandonedStaging(const fs::path& parent, const std::string& prefix) {
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(parent, ec)) {
    const std::string name = entry.path().filename().string();
    const std::size_t mark = name.find(".partial-");
    if (name.rfind(prefix, 0) != 0 || name.front() != '.' || mark == std::string::npos)
      continue;
    if (!Alive(std::strtol(name.c_str() + mark + 9, nullptr, 10)))
      fs::remove_all(entry.path(), ec);
  }
}

// The permissions a plain mkdir would give (mkdtemp's are 0700).
fs::perms DirectoryPermissions() {
  const mode_t mask = umask(0);
  umask(mask);
  return fs::perms::all & ~static_cast<fs::perms>(mask);
}

std::vector<ManifestEntry> ListFiles(const fs::path& root) {
  std::vector<ManifestEntry> files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file())
      continue;
    const std::string path = entry.path().lexically_relative(root).generic_string();
    if (path == kManifest)
      continue;
    files.push_back({path, entry.file_size(), Sha256OfFile(entry.path())});
  }
  std::sort(files.begin(), files.end(),
            [](const ManifestEntry& a, const ManifestEntry& b) { return a.path < b.path; });
  return files;
}

// Puts `from` where `to` is in one step when the filesystem can (RENAME_EXCHANGE); else in two
// renames, between which `to` is briefly absent (never a mix). Afterwards `from` holds the old.
void SwapIn(const fs::path& from, const fs::path& to) {
  if (renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_EXCHANGE) == 0)
    return;
  if (errno != EINVAL && errno != ENOSYS) {
    throw std::runtime_error("cannot replace " + Quoted(to) + " by " + Quoted(from) + ": " +
                             std::strerror(errno));
  }
  fs::path old = from;
  old += ".old";
  fs::rename(to, old);
  fs::rename(from, to);
  fs::rename(old, from);
}

}  // namespace

void RemoveAbandonedStagingIn(const fs::path& parent) {
  RemoveAbandonedStaging(parent, ".");
}

bool MayReplaceAsRunDirectory(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return false;
  if (fs::is_empty(dir, ec))
    return true;
  return std::any_of(std::begin(kRunFiles), std::end(kRunFiles),
                     [&](const char* name) { return fs::exists(dir / name, ec); });
}

RunDirectoryWriter::RunDirectoryWriter(fs::path dir) : dir_(Normal(dir)) {
  std::error_code ec;
  if (fs::exists(dir_, ec) && !MayReplaceAsRunDirectory(dir_)) {
    throw std::runtime_error(Quoted(dir_) +
                             " exists and is not a run directory (no manifest.json, "
                             "summary.json or config.resolved.toml): choose another --out, or "
                             "remove it");
  }
  fs::create_directories(dir_.parent_path(), ec);
  if (ec) {
    throw std::runtime_error("output directory " + Quoted(dir_) + " is not writable: cannot " +
                             "create " + Quoted(dir_.parent_path()) + ": " + ec.message());
  }
  RemoveAbandonedStaging(dir_.parent_path(), StagingPrefix(dir_));
  std::string name =
      (dir_.parent_path() / (StagingPrefix(dir_) + std::to_string(getpid()) + "-XXXXXX")).string();
  if (mkdtemp(name.data()) == nullptr) {
    throw std::runtime_error("output directory " + Quoted(dir_) + " is not writable: cannot " +
                             "write in " + Quoted(dir_.parent_path()) + ": " +
                             std::strerror(errno));
  }
  staging_ = name;
  fs::permissions(staging_, DirectoryPermissions(), ec);
}

RunDirectoryWriter::~RunDirectoryWriter() {
  if (!done_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void RunDirectoryWriter::Commit(const std::string& experiment) {
  nlohmann::ordered_json manifest;
  manifest["teleopsim"] = std::string(Version()) + " (" + std::string(Revision()) + ")";
  manifest["experiment"] = experiment;
  manifest["files"] = nlohmann::ordered_json::array();
  for (const ManifestEntry& f : ListFiles(staging_))
    manifest["files"].push_back({{"path", f.path}, {"bytes", f.bytes}, {"sha256", f.sha256}});
  WriteFileAtomic(staging_ / kManifest, manifest.dump(2) + "\n");
  std::error_code ec;
  if (fs::exists(dir_, ec)) {
    if (!MayReplaceAsRunDirectory(dir_))
      throw std::runtime_error(Quoted(dir_) + " was replaced by something else during the run");
    SwapIn(staging_, dir_);
    fs::remove_all(staging_, ec);
  } else {
    fs::rename(staging_, dir_);
  }
  done_ = true;
}

fs::path RunDirectoryWriter::interrupted_dir() const {
  fs::path kept = dir_;
  kept += ".interrupted";
  return kept;
}

void RunDirectoryWriter::KeepAsInterrupted() {
  const fs::path kept = interrupted_dir();
  fs::remove_all(kept);
  fs::rename(staging_, kept);
  done_ = true;
}

RunManifest VerifyRunDirectory(const fs::path& dir) {
  if (!fs::is_directory(dir))
    throw IncompleteRun("run directory " + Quoted(dir) + " does not exist");
  const fs::path file = dir / kManifest;
  if (!fs::exists(file)) {
    throw IncompleteRun(Quoted(dir) +
                        " is not a complete run directory: manifest.json is missing (an "
                        "interrupted run, or one from an older teleopsim); run it again");
  }
  RunManifest manifest;
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadText(file, "run manifest"));
    manifest.experiment = j.at("experiment").get<std::string>();
    manifest.version = j.at("teleopsim").get<std::string>();
    for (const nlohmann::json& f : j.at("files")) {
      manifest.files.push_back({f.at("path").get<std::string>(),
                                f.at("bytes").get<std::uintmax_t>(),
                                f.at("sha256").get<std::string>()});
    }
  } catch (const nlohmann::json::exception& e) {
    throw IncompleteRun(file.string() + ": malformed manifest: " + e.what());
  }
  bool has_summary = false;
  for (const ManifestEntry& f : manifest.files) {
    const fs::path relative = fs::path(f.path).lexically_normal();
    if (relative.is_absolute() || relative.empty() || *relative.begin() == "..")
      throw IncompleteRun(file.string() + ": file '" + f.path + "' lies outside the directory");
    const fs::path path = dir / relative;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec) || fs::file_size(path, ec) != f.bytes ||
        Sha256OfFile(path) != f.sha256) {
      throw IncompleteRun(Quoted(dir) + ": " + f.path +
                          " does not match manifest.json (missing, changed or truncated since "
                          "the run); run it again");
    }
    has_summary = has_summary || f.path == "summary.json";
  }
  if (!has_summary)
    throw IncompleteRun(file.string() + ": lists no summary.json");
  return manifest;
}

}  // namespace teleopsim::app

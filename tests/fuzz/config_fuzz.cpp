// Fuzzes a scenario file as `teleopsim run --config FILE` reads it: the TOML layers resolved
// through the schema (with the vehicle file the scenario names), then the run's setup (settings,
// delay models, car and track), as PrepareRun checks them before a run starts. The input is
// written to scenarios/input.toml in a scratch directory whose tracks/ and vehicles/ link to the
// assets, so the committed scenarios' relative paths ("../tracks/paper.toml") resolve as they do
// in assets/. A resolved configuration must survive its own ToToml(): the text every output
// directory records as config.resolved.toml must resolve to the same configuration.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "app/config/config.h"
#include "app/config/config_keys.h"
#include "app/config/config_options.h"
#include "app/config/data_dir.h"
#include "app/config/run_setup.h"
#include "tests/fuzz/fuzz_scratch.h"

namespace {

namespace app = teleopsim::app;
namespace fs = std::filesystem;

void LinkAssets() {
  for (const char* folder : {"tracks", "vehicles"}) {
    const fs::path link = teleopsim::fuzz::ScratchDir() / folder;
    if (!fs::exists(fs::symlink_status(link)))
      fs::create_directory_symlink(app::AssetDir() / folder, link);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const app::ConfigSchema schema = app::BuildSchema();
  static const bool linked = (LinkAssets(), true);
  (void)linked;
  app::ConfigOptions options;
  options.config_file = teleopsim::fuzz::WriteScratch("scenarios/input.toml", data, size).string();
  std::optional<app::Config> config;
  try {
    config = options.Resolve(schema);
  } catch (const std::runtime_error&) {
    return 0;  // ConfigError (a TOML error, unknown key, value out of range) and unreadable files
  }

  const std::string text = config->ToToml();
  const fs::path resolved = teleopsim::fuzz::WriteScratch(
      "resolved.toml", reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  try {
    if (!(app::Config::Resolve(schema, resolved, {}) == *config)) {
      std::fprintf(stderr, "config_fuzz: ToToml() resolves to another configuration:\n%s\n",
                   text.c_str());
      std::abort();
    }
  } catch (const app::ConfigError& e) {
    std::fprintf(stderr, "config_fuzz: ToToml() does not resolve: %s\n%s\n", e.what(),
                 text.c_str());
    std::abort();
  }

  try {
    app::PrepareRun(*config);
  } catch (const std::runtime_error&) {
    // a key the schema allows that the run cannot use: a delay model that cannot be sampled, a
    // contradicting car, an invalid or missing track file
  }
  return 0;
}

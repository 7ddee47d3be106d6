// `teleopsim render RUN_DIR`: a finished run drawn again from its timeseries, without simulating,
// e.g. with another camera, size or frame rate.
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "app/cli/commands.h"
#include "app/io/timeseries_reader.h"
#include "app/video/video_output.h"

namespace teleopsim::app {
namespace {

struct RenderOptions {
  std::filesystem::path run_dir;
  std::filesystem::path out;  // empty: the run directory
  VideoOptions video;
};

int Render(const RenderOptions& o) {
  if (!o.video.any())
    throw std::runtime_error("nothing to render: give --video [FILE], --frames or --snapshot T");
  const std::filesystem::path out = o.out.empty() ? o.run_dir : o.out;
  const RecordedRun run = RecordedRun::Read(o.run_dir);
  ValidateVideoOptions(o.video, out, run.sim_time_s());

  const auto wall_start = std::chrono::steady_clock::now();
  FrameWriter writer(o.video, out, run.track(), run.vehicle(), run.mode());
  try {
    for (const double t : SampleTimes(o.video, run.sim_time_s())) {
      writer.Consume(run.SampleAt(t));
    }
  } catch (const Interrupted& stop) {
    return writer.Abandon(stop);
  }
  writer.Finish();
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  std::printf("%s on %s (%s): %.1f s simulated, rendered in %.2f s wall\n", run.mode().c_str(),
              run.track_name().c_str(), run.vehicle_name().c_str(), run.sim_time_s(), wall_s);
  for (const std::string& line : writer.Report()) {
    std::printf("%s\n", line.c_str());
  }
  return 0;
}

}  // namespace

CommandRunner AddRenderCommand(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "draw a finished run again from its timeseries.csv, without simulating");
  cmd->add_option("run_dir", options->run_dir, "run directory (of teleopsim run)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", options->out,
                  "directory for the default video, frames and snapshots (default RUN_DIR)");
  AddVideoOptions(*cmd, &options->video);
  return [cmd, options] { return *cmd ? Render(*options) : -1; };
}

}  // namespace teleopsim::app

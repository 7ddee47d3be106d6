// End to end: inputs a user may hand any command by mistake (issue 16). Each is read once, bounded,
// checked like the key it sets, and refused in one line that names the file or flag, the key and
// what is allowed, with exit code 1 and nothing written.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "tests/app/run_cli.h"

namespace {

using namespace teleopsim::testing_cli;

const fs::path kShort = fs::path(TELEOPSIM_TEST_DATA_DIR) / "short.toml";
const std::string kBinary = TELEOPSIM_BINARY;
// a command that hangs (a FIFO opened twice) fails the test instead of stalling it
const std::string kTimeout = "timeout 60 ";

// the error is one line: "teleopsim: error: ..." and nothing after it
void ExpectOneLineError(const RunResult& r, const std::string& expected, const std::string& what) {
  EXPECT_EQ(r.exit_code, 1) << what << "\n" << r.output;
  const std::size_t at = r.output.find("teleopsim: error: ");
  ASSERT_NE(at, std::string::npos) << what << "\n" << r.output;
  const std::string line = r.output.substr(at);
  EXPECT_EQ(line.find('\n'), line.size() - 1) << what << "\n" << r.output;
  EXPECT_NE(line.find(expected), std::string::npos) << what << "\n" << r.output;
}

TEST(BadInput, ConfigOnAPipeIsReadOnce) {
  // the vehicle file's first pass used to consume the pipe; the second read nothing
  const RunResult r = RunShell("printf '[run]\\nseed = 7\\n' | " + kTimeout + kBinary +
                               " config --config /dev/stdin");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("seed = 7 "), std::string::npos) << r.output;
}

TEST(BadInput, ConfigOnAFifoIsReadOnce) {
  // a FIFO opened a second time has no writer left and used to hang
  const fs::path dir = FreshDir("fifo_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path fifo = dir / "scenario.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const RunResult r = RunShell("printf '[run]\\nseed = 9\\n' > " + fifo.string() + " & " +
                               kTimeout + kBinary + " config --config " + fifo.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("seed = 9 "), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(BadInput, DelayTraceOnAFifoIsReadOnce) {
  // checking the delay model and then running it used to read the trace twice
  const fs::path dir = FreshDir("trace_fifo_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path fifo = dir / "trace.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path out = dir / "run";
  const RunResult r = RunShell(
      "printf 'delay_s\\n0.2\\n0.25\\n' > " + fifo.string() + " & " + kTimeout + kBinary +
      " run --mode delay-lookahead --speed 20 --track " + kShort.string() +
      " --set delay.downlink.kind=trace" + " --set delay.downlink.trace_file=" + fifo.string() +
      " --set run.max_time_s=1 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  fs::remove_all(dir);
}

TEST(BadInput, FlagsTakeTheirKeysValuesOnly) {
  // each flag was once a typed value with a sentinel for "unset": nan, -1 and '' slipped through
  struct Case {
    std::string args;
    std::string expected;
  };
  const std::string run = "run --mode delay-stanley ";
  for (const Case& c : std::vector<Case>{
           {run + "--speed nan", "--speed nan: key 'run.speed_kmh' "},
           {run + "--speed inf", "--speed inf: key 'run.speed_kmh' "},
           {run + "--speed 61", "--speed 61: key 'run.speed_kmh' must be in (0, 60] km/h, got 61"},
           {run + "--speed 20 --seed -1", "--seed -1: key 'run.seed' must be in [0, 4e+18]"},
           {run + "--speed 20 --track ''",
            "--track : key 'track.file' must name a file, got an empty path"},
           {"run --mode '' --speed 20", "--mode : key 'run.mode' must be one of"},
           {run + "--speed 20 --realtime nan", "--realtime nan: key 'nmpc.realtime_deadline_ms'"},
           {"track --track ''", "--track : key 'track.file' must name a file"},
           {"sweep --speeds 20,nan", "--speeds nan: key 'run.speed_kmh'"},
           {"sweep --speeds 0", "--speeds 0: key 'run.speed_kmh' must be in (0, 60] km/h, got 0"},
           {"sweep --jobs 0", "--jobs 0: must be at least 1"},
           {"sweep --seeds 100000",
            "--modes x --speeds x --seeds make 5600000 runs (allowed: at most "
            "10000)"},
           {"tune --driver stanley --speeds nan", "--speeds nan: key 'run.speed_kmh'"},
           {"tune --driver stanley --speeds 20,14", "--speeds: must increase"},
           {"tune --driver lookahead --points 2", "--points 2: must be at least 3"},
           {"tune --driver lookahead --points 100000",
            "--speeds x --points make 700000 runs (allowed: at most 10000)"},
       }) {
    const fs::path out = FreshDir("bad_flag");
    ExpectOneLineError(RunTeleopsim(c.args + " --out " + out.string()), c.expected, c.args);
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

TEST(BadInput, JobsAreCappedAtTheCores) {
  const fs::path out = FreshDir("jobs_cap");
  const RunResult r = RunTeleopsim(
      "sweep --modes nodelay-lookahead --speeds 20 --jobs 400 "
      "--set run.max_time_s=1 --set track.file=" +
      kShort.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--jobs 400: using "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("400 worker"), std::string::npos) << r.output;
}

TEST(BadInput, SizesHaveLimits) {
  const fs::path out = FreshDir("bad_size");
  ExpectOneLineError(RunTeleopsim("config --config /dev/zero"),
                     "/dev/zero: config file is larger than the limit of 64 MiB", "/dev/zero");
  ExpectOneLineError(RunTeleopsim("run --mode delay-srpt --speed 20 --snapshot 1 --size "
                                  "100000x100000 --out " +
                                  out.string()),
                     "--size 100000x100000: must be at most 7680x4320", "--size");
  EXPECT_FALSE(fs::exists(out));
}

TEST(BadInput, OutOfMemoryNamesTheCommand) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of shadow memory: no ulimit -v applies";
#endif
  // the longest track allowed at the finest spacing (1e6 samples) under a 400 MB address space
  const fs::path dir = FreshDir("bad_alloc");
  fs::create_directories(dir);
  std::ofstream(dir / "long.toml") << "name = \"long\"\nwidth_m = 5.0\nregions = [\"A\"]\n"
                                      "[[segment]]\nregion = \"A\"\ntype = \"straight\"\n"
                                      "length_m = 5000\n";
  const RunResult r =
      RunShell("ulimit -v 400000; " + kBinary + " track --track " + (dir / "long.toml").string() +
               " --set track.sample_spacing_m=0.005 --out " + (dir / "out").string());
  ExpectOneLineError(r, "teleopsim: error: track: out of memory", "ulimit -v");
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(BadInput, MessagesSayWhatTheFileMustBe) {
  const fs::path out = FreshDir("bad_message");
  ExpectOneLineError(RunTeleopsim("track --track " + kAssets.string() + " --out " + out.string()),
                     kAssets.string() + ": is a directory, not a track file", "--track DIR");
  ExpectOneLineError(
      RunTeleopsim("run --mode delay-lookahead --speed 20 --set delay.uplink.kind=trace --out " +
                   out.string()),
      "key 'delay.uplink.trace_file' is required for delay.uplink.kind = trace", "kind=trace");
  ExpectOneLineError(RunTeleopsim("run --mode delay-lookahead --speed 20 --set "
                                  "delay.downlink.kind=trace --set delay.downlink.trace_file=" +
                                  kAssets.string() + " --out " + out.string()),
                     "key 'delay.downlink.trace_file': " + kAssets.string() +
                         ": is a directory, not a delay trace",
                     "trace directory");
  EXPECT_FALSE(fs::exists(out));
}

TEST(BadInput, NamesThatWouldBreakACsvAreRefused) {
  const fs::path dir = FreshDir("bad_names");
  fs::create_directories(dir);
  const fs::path track = dir / "comma.toml";
  std::string text = Slurp(kShort);
  text.replace(text.find("[\"A\", \"B\", \"C\"]"), 15, "[\"a,b\", \"B\", \"C\"]");
  std::ofstream(track) << text;
  ExpectOneLineError(
      RunTeleopsim("track --track " + track.string() + " --out " + (dir / "out").string()),
      track.string() + ": key 'regions': each name must be 1-64 characters of", "region a,b");
  ExpectOneLineError(RunTeleopsim("config --set 'vehicle.name=a,b'"),
                     "--set vehicle.name=a,b: key 'vehicle.name' must be 1-64 characters",
                     "vehicle");
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(BadInput, BinaryBytesAreEscapedInMessages) {
  const fs::path dir = FreshDir("bad_bytes");
  fs::create_directories(dir);
  const fs::path file = dir / "binary.toml";
  std::ofstream(file, std::ios::binary) << std::string("[run]\nseed = \"\x01\x02\xff\"\n", 19);
  const RunResult r = RunTeleopsim("config --config " + file.string());
  ExpectOneLineError(r, file.string() + ": line 2", "binary");
  for (const char raw : {'\x01', '\x02', '\xff'})
    EXPECT_EQ(r.output.find(raw), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(BadInput, WriteErrorsNameThePathAndTheReason) {
  // a file size limit makes writing fail with EFBIG as a full disk would with ENOSPC
  const fs::path out = FreshDir("write_error");
  const RunResult r =
      RunShell("trap '' XFSZ; ulimit -f 64; " + kBinary + " track --out " + out.string());
  ExpectOneLineError(r, "File too large", "ulimit -f");
  EXPECT_NE(r.output.find(out.string()), std::string::npos) << r.output;
}

}  // namespace

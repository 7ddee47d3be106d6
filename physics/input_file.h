#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

// Reading the files a user hands teleopsim (configuration, track, vehicle, delay trace, gains,
// run directories), and quoting what was read in messages. It sits in the lowest layer so that
// physics, control and app read every input the same way (docs/design.md section 11).
namespace teleopsim::physics {

// Every input is read whole into memory, so each has a size limit: a runaway input (/dev/zero,
// a wrong file) ends in a message instead of exhausting memory. 64 MiB is ~1000x the largest
// configuration or track file; run outputs (timeseries.csv ~25 kB per simulated second, nmpc.csv
// ~3 kB per solve) reach ~90 MB at run.max_time_s' limit of 3600 s, hence 256 MiB for them.
inline constexpr std::size_t kMaxInputBytes = std::size_t{64} << 20;
inline constexpr std::size_t kMaxRunOutputBytes = std::size_t{256} << 20;

// A file that cannot be read or is too large; the message names the file and says why.
class InputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The whole of `file`, read once: a pipe (`--config <(...)`) or a FIFO works like a regular file.
// `what` names the file's role in messages ("track file"). Throws InputFileError naming the path
// and the errno text, for a directory, and once more than `max_bytes` arrive.
std::string ReadInputFile(const std::filesystem::path& file, std::string_view what,
                          std::size_t max_bytes = kMaxInputBytes);

// `text` fit to quote in a one-line message: control bytes, DEL and bytes that are not UTF-8 as
// \xNN, backslash as \\, and cut to `max_bytes` of the input with "..." appended.
std::string Printable(std::string_view text, std::size_t max_bytes = 80);

// "1 KiB", "64 MiB": a limit in messages.
std::string FormatBytes(std::size_t bytes);

}  // namespace teleopsim::physics

#include "render/video_sink.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace teleopsim::render {
namespace {

constexpr int kPipeSize_bytes = 1 << 20;  // fewer wake-ups per 3.7 MB frame at 720p
constexpr std::size_t kLogTail = 2000;    // bytes of ffmpeg's log quoted in errors

std::runtime_error MissingFfmpeg(const std::string& ffmpeg, const std::string& detail) {
  return std::runtime_error("video output needs ffmpeg, but '" + ffmpeg + "' " + detail +
                            ": apt-get install ffmpeg (or run tools/setup)");
}

pid_t WaitFor(pid_t pid, int* status) {
  pid_t r = -1;
  do {
    r = ::waitpid(pid, status, 0);
  } while (r < 0 && errno == EINTR);
  return r;
}

std::vector<char*> Argv(std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (std::string& a : args) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  return argv;
}

std::string Text(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", value);
  return text;
}

}  // namespace

void VideoSink::Check(const std::string& ffmpeg) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  std::vector<std::string> args = {ffmpeg, "-version"};
  std::vector<char*> argv = Argv(args);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    throw MissingFfmpeg(ffmpeg, std::string("cannot be started (") + std::strerror(rc) + ")");
  }
  int status = 0;
  if (WaitFor(pid, &status) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw MissingFfmpeg(ffmpeg, "-version failed");
  }
}

VideoSink::VideoSink(const std::filesystem::path& path, int width, int height, double fps,
                     const VideoConfig& config)
    : path_(path), width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw std::invalid_argument("video size must be positive and even (yuv420p), got " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  if (!(fps > 0.0)) {
    throw std::invalid_argument("video frame rate must be positive, got " + Text(fps));
  }
  Check(config.ffmpeg);

  const std::string ext = path.has_extension() ? path.extension().string() : ".mp4";
  final_path_ = path.string();
  tmp_path_ = (path.parent_path() / (path.stem().string() + ".tmp" + ext)).string();
  log_path_ = tmp_path_ + ".log";
  if (path.has_parent_path()) {
    std::filesystem::create_directories(path.parent_path());
  }

  // close-on-exec on both ends: no other child may hold the write end, or ffmpeg never sees EOF
  int fds[2] = {-1, -1};
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("cannot create a pipe to ffmpeg: ") +
                             std::strerror(errno));
  }
  ::fcntl(fds[1], F_SETPIPE_SZ, kPipeSize_bytes);  // a hint: the default size only costs speed

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t signals;
  sigemptyset(&signals);
  posix_spawnattr_setsigmask(&attr, &signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &signals);

  std::vector<std::string> args = {config.ffmpeg,
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgba",
                                   "-s",
                                   std::to_string(width) + "x" + std::to_string(height),
                                   "-r",
                                   Text(fps),
                                   "-i",
                                   "-",
                                   "-an",
                                   "-c:v",
                                   "libx264",
                                   "-preset",
                                   config.preset,
                                   "-crf",
                                   std::to_string(config.crf),
                                   "-pix_fmt",
                                   "yuv420p",
                                   "-movflags",
                                   "+faststart",
                                   "-f",
                                   "mp4",
                                   "-y",
                                   tmp_path_};
  std::vector<char*> argv = Argv(args);
  const int rc = posix_spawnp(&pid_, config.ffmpeg.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    throw MissingFfmpeg(config.ffmpeg,
                        std::string("cannot be started (") + std::strerror(rc) + ")");
  }
  fd_ = fds[1];
}

VideoSink::~VideoSink() {
  CloseNoThrow();
}

void VideoSink::Write(const Image& frame) {
  if (closed_) {
    throw std::runtime_error("video " + final_path_ + " is already closed");
  }
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgba.size() != static_cast<std::size_t>(width_) * height_ * 4) {
    throw std::invalid_argument("video frame is " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + ", the video " +
                                std::to_string(width_) + "x" + std::to_string(height_));
  }
  // a dead ffmpeg must surface as EPIPE here, not as a SIGPIPE that kills the whole process
  sigset_t pipe_signal;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  sigset_t old_mask;
  pthread_sigmask(SIG_BLOCK, &pipe_signal, &old_mask);
  sigset_t pending;
  sigpending(&pending);
  const bool was_pending = sigismember(&pending, SIGPIPE) == 1;

  const std::uint8_t* p = frame.rgba.data();
  std::size_t left = frame.rgba.size();
  int error = 0;
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      error = errno;
      break;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (error == EPIPE && !was_pending) {
    const timespec no_wait{0, 0};
    sigtimedwait(&pipe_signal, nullptr, &no_wait);
  }
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  if (error != 0) {
    CloseNoThrow();
    throw std::runtime_error(ErrorWithLog("ffmpeg stopped taking frames for " + final_path_ + " (" +
                                          std::strerror(error) + ")"));
  }
  ++frames_;
}

void VideoSink::Close() {
  if (!CloseNoThrow()) {
    throw std::runtime_error(ErrorWithLog("ffmpeg did not finish " + final_path_));
  }
}

bool VideoSink::CloseNoThrow() noexcept {
  bool expected = false;
  if (!closed_.compare_exchange_strong(expected, true)) {
    return ok_;
  }
  const int saved_errno = errno;  // a signal handler must not disturb the code it interrupted
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  bool ok = false;
  if (pid_ > 0) {
    int status = 0;
    ok = WaitFor(pid_, &status) == pid_ && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
  if (ok) {
    ok = ::rename(tmp_path_.c_str(), final_path_.c_str()) == 0;
  }
  if (ok) {
    ::unlink(log_path_.c_str());
  }
  ok_ = ok;
  errno = saved_errno;
  return ok;
}

std::string VideoSink::ErrorWithLog(const std::string& what) const {
  std::ifstream in(log_path_, std::ios::binary);
  std::string log((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (log.size() > kLogTail) {
    log = "..." + log.substr(log.size() - kLogTail);
  }
  return what + "; ffmpeg log " + log_path_ + (log.empty() ? " is empty" : ":\n" + log);
}

}  // namespace teleopsim::render

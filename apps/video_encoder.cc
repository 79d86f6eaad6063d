#include "apps/video_encoder.h"

#include "apps/output_paths.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <stdexcept>

extern char** environ;

namespace t2m::apps {
VideoEncoder::VideoEncoder(const std::string& out, int width, int height,
                           double fps)
    : out_(out),
      partial_(out + ".partial.mp4"),
      frame_bytes_(static_cast<size_t>(width) * height * 3) {
  CheckWritableFile(out);
  int fds[2];
  if (::pipe(fds) != 0)
    throw std::runtime_error(std::string("render: pipe: ") +
                             std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(fps);
  // The path is one argument, whatever characters it holds.
  std::vector<std::string> args = {
      "ffmpeg",   "-nostdin", "-loglevel", "error",    "-y",      "-f",
      "rawvideo", "-pix_fmt", "rgb24",     "-s",       size,      "-r",
      rate,       "-i",       "-",         "-pix_fmt", "yuv420p", "-vcodec",
      "libx264",  "-f",       "mp4",       partial_};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc =
      posix_spawnp(&pid_, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    pid_ = -1;
    throw std::runtime_error(
        rc == ENOENT
            ? "render: ffmpeg not found (apt-get install ffmpeg)"
            : std::string("render: cannot start ffmpeg: ") + std::strerror(rc));
  }
  pipe_ = fds[1];
  // A write to a pipe whose reader died must fail with EPIPE, not kill us.
  std::signal(SIGPIPE, SIG_IGN);
}

VideoEncoder::~VideoEncoder() { Abort(); }

void VideoEncoder::Abort() {
  if (pipe_ >= 0) ::close(pipe_), pipe_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  std::error_code ec;
  std::filesystem::remove(partial_, ec);
}

void VideoEncoder::Write(const std::vector<uint8_t>& rgb) {
  if (rgb.size() != frame_bytes_)
    throw std::runtime_error("render: frame of " + std::to_string(rgb.size()) +
                             " bytes, expected " +
                             std::to_string(frame_bytes_));
  size_t done = 0;
  while (done < rgb.size()) {
    const ssize_t n = ::write(pipe_, rgb.data() + done, rgb.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      Abort();
      throw std::runtime_error("render: ffmpeg stopped reading frames for '" +
                               out_ + "'");
    }
    done += static_cast<size_t>(n);
  }
}

void VideoEncoder::Finish() {
  ::close(pipe_);
  pipe_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    Abort();
    throw std::runtime_error("render: ffmpeg failed to encode '" + out_ + "'");
  }
  std::error_code ec;
  std::filesystem::rename(partial_, out_, ec);
  if (ec) {
    Abort();
    throw std::runtime_error("render: cannot move the video to '" + out_ +
                             "': " + ec.message());
  }
}

}  // namespace t2m::apps

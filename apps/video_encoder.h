// Frames to an .mp4 through ffmpeg, started with posix_spawn and an
// argument vector (never a shell, so no path can inject a command), fed raw
// RGB frames on a pipe. The video is written under a temporary name and
// renamed by Finish(); a failed or abandoned encode leaves nothing behind.
#ifndef T2M_APPS_VIDEO_ENCODER_H_
#define T2M_APPS_VIDEO_ENCODER_H_

#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace t2m::apps {

class VideoEncoder {
 public:
  // Checks the output and starts ffmpeg; throws std::runtime_error if
  // ffmpeg is missing or the output cannot be written.
  VideoEncoder(const std::string& out, int width, int height, double fps);
  ~VideoEncoder();  // kills an unfinished ffmpeg and removes its file
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // One width × height × 3 frame; throws if ffmpeg stopped reading.
  void Write(const std::vector<uint8_t>& rgb);
  // Closes the pipe, waits for ffmpeg and renames the video into place.
  void Finish();

 private:
  void Abort();

  std::string out_, partial_;
  size_t frame_bytes_;
  int pipe_ = -1;
  pid_t pid_ = -1;
};

}  // namespace t2m::apps

#endif  // T2M_APPS_VIDEO_ENCODER_H_

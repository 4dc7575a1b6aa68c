// How frames are asked for, as the command line writes it (`hunt run --frames`, `hunt render`,
// `hunt view`): strings still to be checked by frame_settings (render/frames_recorder.h).
#pragma once

#include <string>

namespace hunt {

struct FrameCliOptions {
  bool frames = false;                    // hunt run: --frames
  int every = 1;                          // --every K: every K-th step (and always the last)
  std::string size = "800x800";           // --size WxH
  std::string overlay = "trails,leader";  // --overlay sensors,ideal,... | all | none
  bool video = false;                     // --video: DIR/frames.mp4 with ffmpeg
};

}  // namespace hunt

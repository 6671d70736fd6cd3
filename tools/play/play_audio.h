// The sound device of `hudsim play`: SDL's audio callback renders the synthesiser (play_synth.h)
// from the shared atomic parameters. Without a sound device (or with SDL_AUDIODRIVER=dummy in tests)
// play runs silent or through SDL's dummy driver; it never fails for want of sound.
#pragma once

#include <string>

#include "tools/play/play_synth.h"

namespace hudsim::play {

class AudioOutput {
 public:
  // Opens the default device (48 kHz mono float); when it cannot, ok() is false and why() says why.
  explicit AudioOutput(SoundParams& params);
  ~AudioOutput();
  AudioOutput(const AudioOutput&) = delete;
  AudioOutput& operator=(const AudioOutput&) = delete;
  bool ok() const { return device_ != 0; }
  const std::string& why() const { return why_; }
  const std::string& driver() const { return driver_; }

 private:
  static void callback(void* self, unsigned char* stream, int bytes);
  SoundParams& params_;
  EngineSynth synth_;
  unsigned device_ = 0;
  std::string why_, driver_;
};

}  // namespace hudsim::play

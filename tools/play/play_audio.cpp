#include "tools/play/play_audio.h"

#include <SDL.h>

namespace hudsim::play {

AudioOutput::AudioOutput(SoundParams& params) : params_(params) {
  if (SDL_InitSubSystem(SDL_INIT_AUDIO) != 0) {
    why_ = SDL_GetError();
    return;
  }
  SDL_AudioSpec want{}, have{};
  want.freq = 48000;
  want.format = AUDIO_F32SYS;
  want.channels = 1;
  want.samples = 512;  // ~11 ms a buffer
  want.callback = &AudioOutput::callback;
  want.userdata = this;
  device_ = SDL_OpenAudioDevice(nullptr, 0, &want, &have, SDL_AUDIO_ALLOW_FREQUENCY_CHANGE);
  if (device_ == 0) {
    why_ = SDL_GetError();
    return;
  }
  synth_ = EngineSynth(SynthConfig{4, 9, static_cast<double>(have.freq)});
  if (const char* d = SDL_GetCurrentAudioDriver()) driver_ = d;
  SDL_PauseAudioDevice(device_, 0);
}

AudioOutput::~AudioOutput() {
  if (device_) SDL_CloseAudioDevice(device_);
}

void AudioOutput::callback(void* self, unsigned char* stream, int bytes) {
  auto* a = static_cast<AudioOutput*>(self);
  a->synth_.render(a->params_, std::span<float>(reinterpret_cast<float*>(stream), static_cast<std::size_t>(bytes) / sizeof(float)));
}

}  // namespace hudsim::play

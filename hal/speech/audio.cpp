// Audio in WAV files and resampling — see audio.hpp.
#include "hal/speech/audio.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

namespace osm::hal::speech {
namespace {

std::uint32_t u32(const unsigned char* p) {
  return p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
std::uint16_t u16(const unsigned char* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }

void put32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xff);
}
void put16(std::string& out, std::uint16_t v) {
  out += static_cast<char>(v & 0xff);
  out += static_cast<char>(v >> 8);
}

}  // namespace

// The sample rates a recording of speech has (telephone 8 kHz to studio 96 kHz); anything else
// is a broken header, which would make resampling take minutes or nothing.
constexpr std::uint32_t kMinRate = 8000, kMaxRate = 96000;

Audio read_wav(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SpeechError(path + ": cannot read the file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < 12 || bytes.compare(0, 4, "RIFF") != 0 || bytes.compare(8, 4, "WAVE") != 0) {
    throw SpeechError(path + ": not a WAV file (no RIFF/WAVE header)");
  }
  int channels = 0, bits = 0;
  Audio audio;
  bool have_format = false;
  for (std::size_t at = 12; at + 8 <= bytes.size();) {
    const std::string id = bytes.substr(at, 4);
    const std::size_t size = u32(b + at + 4), body = at + 8;
    if (body + size > bytes.size()) throw SpeechError(path + ": chunk '" + id + "' is cut short");
    if (id == "fmt " && size >= 16) {
      // PCM, or WAVE_FORMAT_EXTENSIBLE (what ffmpeg writes) whose sub-format is PCM.
      const unsigned format = u16(b + body);
      const bool extensible_pcm = format == 0xFFFE && size >= 40 && u16(b + body + 24) == 1;
      if (format != 1 && !extensible_pcm) {
        throw SpeechError(path + ": not PCM (format " + std::to_string(format) + ")");
      }
      channels = u16(b + body + 2);
      const std::uint32_t rate = u32(b + body + 4);
      if (rate < kMinRate || rate > kMaxRate) {
        throw SpeechError(path + ": a sample rate of " + std::to_string(rate) +
                          " a second; only " + std::to_string(kMinRate) + " to " +
                          std::to_string(kMaxRate) + " is read");
      }
      audio.rate = static_cast<int>(rate);
      bits = u16(b + body + 14);
      have_format = true;
    } else if (id == "data") {
      if (!have_format) throw SpeechError(path + ": data before the format chunk");
      if (bits != 16 || channels < 1 || channels > 2) {
        throw SpeechError(path + ": " + std::to_string(bits) + "-bit, " + std::to_string(channels) +
                          " channels; only 16-bit mono or stereo is read");
      }
      const std::size_t frames = size / (2 * static_cast<std::size_t>(channels));
      audio.samples.resize(frames);
      for (std::size_t i = 0; i < frames; ++i) {
        int sum = 0;
        for (int c = 0; c < channels; ++c) {
          sum += static_cast<std::int16_t>(u16(b + body + 2 * (i * channels + c)));
        }
        audio.samples[i] = static_cast<std::int16_t>(sum / channels);
      }
      return audio;
    }
    at = body + size + (size & 1);
  }
  throw SpeechError(path + ": no data chunk");
}

void write_wav(const std::string& path, const Audio& audio) {
  std::string out = "RIFF";
  const auto data = static_cast<std::uint32_t>(2 * audio.samples.size());
  put32(out, 36 + data);
  out += "WAVEfmt ";
  put32(out, 16);
  put16(out, 1);  // PCM
  put16(out, 1);  // mono
  put32(out, static_cast<std::uint32_t>(audio.rate));
  put32(out, static_cast<std::uint32_t>(2 * audio.rate));
  put16(out, 2);
  put16(out, 16);
  out += "data";
  put32(out, data);
  for (std::int16_t s : audio.samples) put16(out, static_cast<std::uint16_t>(s));
  std::ofstream file(path, std::ios::binary);
  if (!(file << out)) throw SpeechError(path + ": cannot write the file");
}

Audio resample(const Audio& audio, int rate) {
  if (rate == audio.rate || audio.samples.empty()) return {rate, audio.samples};
  const double step = static_cast<double>(audio.rate) / rate;  // input samples per output sample
  const double cutoff = std::min(1.0, 1.0 / step);             // of the input's Nyquist frequency
  constexpr int kHalfWidth = 16;                               // zero crossings each side
  const double reach = kHalfWidth / cutoff;
  const auto n_out = static_cast<std::size_t>(std::floor(audio.samples.size() / step));
  Audio out{rate, std::vector<std::int16_t>(n_out)};
  for (std::size_t i = 0; i < n_out; ++i) {
    const double centre = static_cast<double>(i) * step;
    const auto first = static_cast<long>(std::ceil(centre - reach));
    const auto last = static_cast<long>(std::floor(centre + reach));
    double sum = 0;
    for (long k = std::max(0L, first); k <= std::min<long>(last, audio.samples.size() - 1); ++k) {
      const double x = static_cast<double>(k) - centre;
      const double arg = M_PI * cutoff * x;
      const double sinc = x == 0 ? 1.0 : std::sin(arg) / arg;
      const double window = 0.5 + 0.5 * std::cos(M_PI * x / reach);  // Hann
      sum += audio.samples[static_cast<std::size_t>(k)] * cutoff * sinc * window;
    }
    out.samples[i] = static_cast<std::int16_t>(std::clamp(std::lround(sum), -32768L, 32767L));
  }
  return out;
}

}  // namespace osm::hal::speech

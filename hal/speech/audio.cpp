// Audio in WAV files and resampling — see audio.hpp.
#include "hal/speech/audio.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "engine/base/input_file.hpp"
#include "engine/base/output_file.hpp"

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

constexpr unsigned kPcm = 1, kFloat = 3;  // WAVE format codes

// One sample at `p`, little-endian, as a fraction of full scale (8-bit PCM is unsigned).
double sample(const unsigned char* p, int bits, bool floating) {
  if (floating && bits == 32) {
    const std::uint32_t u = u32(p);
    float f;
    std::memcpy(&f, &u, sizeof f);
    return std::isfinite(f) ? f : 0.0;
  }
  if (floating) {
    const std::uint64_t u = u32(p) | (static_cast<std::uint64_t>(u32(p + 4)) << 32);
    double d;
    std::memcpy(&d, &u, sizeof d);
    return std::isfinite(d) ? d : 0.0;
  }
  switch (bits) {
    case 8: return (p[0] - 128) / 128.0;
    case 16: return static_cast<std::int16_t>(u16(p)) / 32768.0;
    case 24: {
      const std::int32_t v = static_cast<std::int32_t>((p[0] << 8) | (p[1] << 16) |
                                                       (static_cast<std::uint32_t>(p[2]) << 24)) >>
                             8;
      return v / 8388608.0;
    }
    default: return static_cast<std::int32_t>(u32(p)) / 2147483648.0;
  }
}

}  // namespace

// The sample rates a recording of speech has (telephone 8 kHz to studio 96 kHz); anything else
// is a broken header, which would make resampling take minutes or nothing.
constexpr std::uint32_t kMinRate = 8000, kMaxRate = 96000;

// A recording is at most this large: an hour of 16 kHz 16-bit mono is 115 MB.
constexpr std::size_t kMaxWavBytes = 256u << 20;

Audio read_wav(const std::string& path) {
  std::string bytes;
  try {
    bytes = read_input(path, kMaxWavBytes, "the recording");
  } catch (const InputError& e) {
    throw SpeechError(e.what());
  }
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < 12 || bytes.compare(0, 4, "RIFF") != 0 || bytes.compare(8, 4, "WAVE") != 0) {
    throw SpeechError(path + ": not a WAV file (no RIFF/WAVE header)");
  }
  int channels = 0, bits = 0;
  bool floating = false;
  Audio audio;
  bool have_format = false;
  for (std::size_t at = 12; at + 8 <= bytes.size();) {
    const std::string id = bytes.substr(at, 4);
    const std::size_t size = u32(b + at + 4), body = at + 8;
    if (body + size > bytes.size()) throw SpeechError(path + ": chunk '" + id + "' is cut short");
    if (id == "fmt " && size >= 16) {
      // PCM or IEEE float, plain or as WAVE_FORMAT_EXTENSIBLE's sub-format (what ffmpeg writes).
      const unsigned format = u16(b + body);
      const unsigned kind = format == 0xFFFE && size >= 40 ? u16(b + body + 24) : format;
      if (kind != kPcm && kind != kFloat) {
        throw SpeechError(path + ": neither PCM nor IEEE float (format " + std::to_string(format) +
                          (format == 0xFFFE ? ", sub-format " + std::to_string(kind) : "") + ")");
      }
      floating = kind == kFloat;
      channels = u16(b + body + 2);
      const std::uint32_t rate = u32(b + body + 4);
      if (rate < kMinRate || rate > kMaxRate) {
        throw SpeechError(path + ": a sample rate of " + std::to_string(rate) + " a second; only " +
                          std::to_string(kMinRate) + " to " + std::to_string(kMaxRate) +
                          " is read");
      }
      audio.rate = static_cast<int>(rate);
      bits = u16(b + body + 14);
      have_format = true;
    } else if (id == "data") {
      if (!have_format) throw SpeechError(path + ": data before the format chunk");
      const bool known =
          floating ? bits == 32 || bits == 64 : bits == 8 || bits == 16 || bits == 24 || bits == 32;
      if (!known || channels < 1 || channels > 2) {
        throw SpeechError(path + ": " + std::to_string(bits) + "-bit " +
                          (floating ? "float" : "PCM") + ", " + std::to_string(channels) +
                          " channels; only 8-, 16-, 24- or 32-bit PCM or 32- or 64-bit float, "
                          "mono or stereo, is read");
      }
      const std::size_t width = static_cast<std::size_t>(bits) / 8;
      const std::size_t frames = size / (width * static_cast<std::size_t>(channels));
      audio.samples.resize(frames);
      for (std::size_t i = 0; i < frames; ++i) {
        double sum = 0;  // of the channels, full scale ±1
        for (int c = 0; c < channels; ++c) {
          sum += sample(
              b + body +
                  width * (i * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)),
              bits, floating);
        }
        const double scaled = std::clamp(sum / channels * 32768, -32768.0, 32767.0);
        audio.samples[i] = static_cast<std::int16_t>(std::lround(scaled));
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
  try {
    write_whole(path, out);
  } catch (const RuntimeError& e) {
    throw SpeechError(e.what());
  }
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

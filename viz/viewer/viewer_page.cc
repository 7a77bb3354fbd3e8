#include "viewer_page.h"

#include "file_write.h"

#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>

#include "viewer_assets.h"

namespace sixmat::viewer {

static_assert(std::endian::native == std::endian::little,
              "the page stores float32 little-endian: byte swapping is not written yet");
static_assert(sizeof(float) == 4 && std::numeric_limits<float>::is_iec559,
              "float must be IEEE float32");

namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

void append_base64(std::string& out, const std::uint8_t* in, std::size_t n) {
  const std::size_t start = out.size();
  out.resize(start + 4 * ((n + 2) / 3));
  char* o = out.data() + start;
  std::size_t i = 0;
  for (; i + 3 <= n; i += 3) {
    const std::uint32_t v =
        (std::uint32_t(in[i]) << 16) | (std::uint32_t(in[i + 1]) << 8) | in[i + 2];
    *o++ = kAlphabet[(v >> 18) & 63];
    *o++ = kAlphabet[(v >> 12) & 63];
    *o++ = kAlphabet[(v >> 6) & 63];
    *o++ = kAlphabet[v & 63];
  }
  if (i < n) {
    std::uint32_t v = std::uint32_t(in[i]) << 16;
    if (i + 1 < n) v |= std::uint32_t(in[i + 1]) << 8;
    *o++ = kAlphabet[(v >> 18) & 63];
    *o++ = kAlphabet[(v >> 12) & 63];
    *o++ = i + 1 < n ? kAlphabet[(v >> 6) & 63] : '=';
    *o++ = '=';
  }
}

void append_float32_base64(std::string& out, const float* values, std::size_t count) {
  append_base64(out, reinterpret_cast<const std::uint8_t*>(values), count * sizeof(float));
}

// Runs of equal values: [[value, length], ...]. Parts and entities hold
// consecutive rows, so a world's particles take a few pairs whatever their number.
void append_runs(std::string& out, const std::vector<int>& values) {
  out += '[';
  std::size_t i = 0;
  bool first = true;
  while (i < values.size()) {
    std::size_t j = i + 1;
    while (j < values.size() && values[j] == values[i]) ++j;
    if (!first) out += ',';
    first = false;
    out += '[' + std::to_string(values[i]) + ',' + std::to_string(j - i) + ']';
    i = j;
  }
  out += ']';
}

std::string number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::string colour_json(const std::array<float, 3>& c) {
  return '[' + number(c[0]) + ',' + number(c[1]) + ',' + number(c[2]) + ']';
}

std::string html_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

int decode_char(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

}  // namespace

std::string base64_encode(const void* bytes, std::size_t size) {
  std::string out;
  append_base64(out, static_cast<const std::uint8_t*>(bytes), size);
  return out;
}

std::vector<std::uint8_t> base64_decode(std::string_view text) {
  if (text.size() % 4 != 0) throw std::invalid_argument("base64: length is not a multiple of 4");
  std::vector<std::uint8_t> out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    const bool last = i + 4 == text.size();
    int v[4];
    int pad = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = text[i + k];
      if (c == '=' && last && k >= 2) {
        v[k] = 0;
        ++pad;
        continue;
      }
      if (pad > 0) throw std::invalid_argument("base64: data after padding");
      v[k] = decode_char(c);
      if (v[k] < 0) throw std::invalid_argument("base64: bad character");
    }
    const std::uint32_t x = (std::uint32_t(v[0]) << 18) | (std::uint32_t(v[1]) << 12) |
                            (std::uint32_t(v[2]) << 6) | std::uint32_t(v[3]);
    out.push_back(static_cast<std::uint8_t>(x >> 16));
    if (pad < 2) out.push_back(static_cast<std::uint8_t>(x >> 8));
    if (pad < 1) out.push_back(static_cast<std::uint8_t>(x));
  }
  return out;
}

std::string float32_base64(const float* values, std::size_t count) {
  std::string out;
  append_float32_base64(out, values, count);
  return out;
}

std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      case '<':
        out += "\\u003c";
        break;
      case '>':
        out += "\\u003e";
        break;
      case '&':
        out += "\\u0026";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);  // UTF-8 passes through
        }
    }
  }
  return out + '"';
}

void check_viewer_data(const ViewerData& d) {
  auto fail = [](const std::string& m) { throw ViewerDataError("viewer data: " + m); };
  const int parts = static_cast<int>(d.parts.size());
  const int entities = static_cast<int>(d.entities.size());
  if (d.moving_entity.size() != d.moving_part.size())
    fail("moving_entity has " + std::to_string(d.moving_entity.size()) + " entries for " +
         std::to_string(d.moving_part.size()) + " moving particles");
  for (int p : d.moving_part)
    if (p < 0 || p >= parts)
      fail("a moving particle's part " + std::to_string(p) + " is not one of the " +
           std::to_string(parts) + " parts");
  for (int e : d.moving_entity)
    if (e < -1 || e >= entities)
      fail("a moving particle's entity " + std::to_string(e) + " is not one of the " +
           std::to_string(entities) + " entities");
  if (d.static_positions.size() != 3 * d.static_part.size())
    fail(std::to_string(d.static_positions.size()) + " static coordinates for " +
         std::to_string(d.static_part.size()) + " static particles");
  for (int p : d.static_part)
    if (p < 0 || p >= parts)
      fail("a static particle's part " + std::to_string(p) + " is not one of the parts");
  for (std::size_t f = 0; f < d.frames.size(); ++f) {
    if (d.frames[f].moving.size() != 3 * d.moving_part.size())
      fail("frame " + std::to_string(f) + " has " + std::to_string(d.frames[f].moving.size()) +
           " coordinates for " + std::to_string(d.moving_part.size()) + " moving particles");
  }
}

std::vector<float> entity_centroids(const ViewerData& d, const ViewerFrame& frame) {
  const std::size_t ne = d.entities.size();
  std::vector<double> sum(3 * ne, 0.0);
  std::vector<long long> count(ne, 0);
  for (std::size_t k = 0; k < d.moving_entity.size(); ++k) {
    const int e = d.moving_entity[k];
    if (e < 0) continue;
    for (int c = 0; c < 3; ++c) sum[3 * e + c] += frame.moving[3 * k + c];
    ++count[e];
  }
  std::vector<float> out(3 * ne, std::numeric_limits<float>::quiet_NaN());
  for (std::size_t e = 0; e < ne; ++e) {
    if (count[e] == 0) continue;
    for (int c = 0; c < 3; ++c) out[3 * e + c] = static_cast<float>(sum[3 * e + c] / count[e]);
  }
  return out;
}

std::string viewer_data_json(const ViewerData& d) {
  check_viewer_data(d);
  std::size_t estimate = 1024 + d.static_positions.size() * 4 * 4 / 3;
  for (const ViewerFrame& f : d.frames)
    estimate += 64 + (f.moving.size() + 7 * f.overlays.size()) * 4 * 4 / 3;
  std::string out;
  out.reserve(estimate);
  out += "{\"format\":\"sixmat-viewer\",\"version\":1,\"title\":" + json_string(d.title);
  out += ",\"live\":";
  out += d.live ? "true" : "false";
  out += ",\"timeStep\":" + number(d.time_step);
  out += ",\"parts\":[";
  for (std::size_t i = 0; i < d.parts.size(); ++i) {
    if (i) out += ',';
    out += "{\"name\":" + json_string(d.parts[i].name) +
           ",\"colour\":" + colour_json(d.parts[i].colour) + '}';
  }
  out += "],\"entities\":[";
  for (std::size_t i = 0; i < d.entities.size(); ++i) {
    if (i) out += ',';
    out += "{\"name\":" + json_string(d.entities[i].name) +
           ",\"colour\":" + colour_json(d.entities[i].colour) + '}';
  }
  out += "],\"moving\":{\"count\":" + std::to_string(d.moving_count()) + ",\"part\":";
  append_runs(out, d.moving_part);
  out += ",\"entity\":";
  append_runs(out, d.moving_entity);
  out += "},\"static\":{\"count\":" + std::to_string(d.static_count()) + ",\"part\":";
  append_runs(out, d.static_part);
  out += ",\"positions\":\"";
  append_float32_base64(out, d.static_positions.data(), d.static_positions.size());
  out += "\"},\"frames\":{\"count\":" + std::to_string(d.frames.size()) + ",\"step\":[";
  for (std::size_t f = 0; f < d.frames.size(); ++f) {
    if (f) out += ',';
    out += std::to_string(d.frames[f].step);
  }
  out += "],\"time\":[";
  for (std::size_t f = 0; f < d.frames.size(); ++f) {
    if (f) out += ',';
    out += number(d.frames[f].time);
  }
  out += "],\"positions\":[";
  for (std::size_t f = 0; f < d.frames.size(); ++f) {
    if (f) out += ',';
    out += "\n\"";
    append_float32_base64(out, d.frames[f].moving.data(), d.frames[f].moving.size());
    out += '"';
  }
  out += "],\"overlays\":[";
  std::vector<float> seg;
  for (std::size_t f = 0; f < d.frames.size(); ++f) {
    if (f) out += ',';
    seg.clear();
    for (const ViewerSegment& s : d.frames[f].overlays) {
      seg.insert(seg.end(), s.from.begin(), s.from.end());
      seg.insert(seg.end(), s.to.begin(), s.to.end());
      seg.push_back(s.hit ? 1.0f : 0.0f);
    }
    out += '"';
    append_float32_base64(out, seg.data(), seg.size());
    out += '"';
  }
  // Tracks: each entity's centroid in every frame (3 floats per frame).
  std::vector<std::vector<float>> tracks(d.entities.size());
  for (const ViewerFrame& f : d.frames) {
    const std::vector<float> c = entity_centroids(d, f);
    for (std::size_t e = 0; e < tracks.size(); ++e)
      tracks[e].insert(tracks[e].end(), c.begin() + 3 * e, c.begin() + 3 * e + 3);
  }
  out += "]},\"tracks\":[";
  for (std::size_t e = 0; e < tracks.size(); ++e) {
    if (e) out += ',';
    out += '"';
    append_float32_base64(out, tracks[e].data(), tracks[e].size());
    out += '"';
  }
  out += "]}";
  return out;
}

std::string viewer_page(const ViewerData& data) {
  const std::string json = viewer_data_json(data);
  std::string page(assets::page_html());
  // Each marker is replaced once, in order of appearance, so that text put in
  // by an earlier replacement is never searched for a later marker.
  const std::string title = html_escape(data.title.empty() ? "sixmat viewer" : data.title);
  std::string out;
  out.reserve(page.size() + json.size() + assets::three_js().size() +
              assets::orbit_controls_js().size() + assets::viewer_js().size() +
              assets::viewer_css().size() + 256);
  struct Piece {
    std::string_view marker;
    std::string_view text;
  };
  const Piece pieces[] = {
      {"@SIXMAT_TITLE@", title},
      {"/*@SIXMAT_CSS@*/", assets::viewer_css()},
      {"@SIXMAT_DATA@", json},
      {"/*@SIXMAT_THREE@*/", assets::three_js()},
      {"/*@SIXMAT_ORBIT_CONTROLS@*/", assets::orbit_controls_js()},
      {"/*@SIXMAT_VIEWER@*/", assets::viewer_js()},
  };
  std::size_t from = 0;
  for (const Piece& p : pieces) {
    const std::size_t at = page.find(p.marker, from);
    if (at == std::string::npos)
      throw std::logic_error("viewer page template lacks " + std::string(p.marker));
    out.append(page, from, at - from);
    out.append(p.text);
    from = at + p.marker.size();
  }
  out.append(page, from, std::string::npos);
  return out;
}

void write_viewer_page(const ViewerData& data, const std::filesystem::path& file) {
  // Atomic, through an unguessable O_EXCL temporary; a link, FIFO or device
  // node where the page goes is refused, never replaced (support/file_write.h).
  write_file_durably(file, viewer_page(data));
}

std::string_view three_js_revision() { return assets::three_revision(); }

}  // namespace sixmat::viewer

#include "lynxstack/api/replay_page.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

#include "lynxstack/api/bad_request.h"

namespace lynxstack::api {
namespace viewer_assets {
// cmake/EmbedViewer.cmake's pieces, each array ending in nullptr.
extern const char* const kPageHtml[];
extern const char* const kPlayerJs[];
extern const char* const kThreeJs[];
}  // namespace viewer_assets

namespace {

using json = nlohmann::ordered_json;

std::string Join(const char* const* pieces) {
  std::string s;
  for (; *pieces != nullptr; ++pieces) s += *pieces;
  return s;
}

std::string Base64(const void* data, std::size_t size) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* b = static_cast<const std::uint8_t*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const std::uint32_t v = std::uint32_t(b[i]) << 16 |
                            (i + 1 < size ? std::uint32_t(b[i + 1]) << 8 : 0u) |
                            (i + 2 < size ? std::uint32_t(b[i + 2]) : 0u);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < size ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < size ? kAlphabet[v & 63] : '=';
  }
  return out;
}

std::int16_t Quantise(double v, double scale) {
  const double q = std::round(v * scale);
  return std::int16_t(std::max(-32767.0, std::min(32767.0, q)));
}

struct Reader {
  std::string path;
  int line = 0;
  [[noreturn]] void Fail(const std::string& what) const {
    throw BadRequest("replay: " + path + ":" + std::to_string(line) + ": " + what);
  }
  double Number(const json& j, const char* field) const {
    if (!j.contains(field) || !j[field].is_number()) Fail(std::string("no number '") + field + "'");
    const double v = j[field].get<double>();
    if (!std::isfinite(v)) Fail(std::string("'") + field + "' is not finite");
    return v;
  }
  // A number the page keeps as a float32: one beyond its range is refused
  // (converting it would be undefined behaviour).
  float Float(double v, const char* field) const {
    if (std::isfinite(v) && std::abs(v) > double(std::numeric_limits<float>::max())) {
      Fail(std::string("'") + field + "' is out of the range of a float");
    }
    return float(v);
  }
};

}  // namespace

json PackReplay(const std::string& path, double fps) {
  std::ifstream in(path);
  if (!in) throw BadRequest("replay: " + path + ": cannot be read");
  return PackReplay(in, path, fps);
}

json PackReplay(std::istream& in, const std::string& path, double fps) {
  Reader r{path, 0};
  std::string text;
  json header;
  std::size_t n_bodies = 0;
  int every = 1;
  double period = 0.0;
  std::vector<std::int16_t> poses;
  std::vector<float> angle, belief;
  json events = json::array(), final_score, policies = {{"red", "?"}, {"blue", "?"}};
  int frames_seen = 0;
  double last_t = -1.0;
  while (std::getline(in, text)) {
    ++r.line;
    if (text.empty()) continue;
    json j;
    try {
      j = json::parse(text);
    } catch (const json::exception& e) {
      r.Fail(std::string("not JSON: ") + e.what());
    }
    // A field of the wrong type (a "format" of 1, a grasp of strings) is a
    // bad line like any other, not an escaping nlohmann::json exception.
    try {
      if (r.line == 1) {
        if (!j.is_object() || j.value("format", "") != "lynxstack-replay") {
          r.Fail("not a lynxstack replay (no \"format\": \"lynxstack-replay\")");
        }
        // Compared as JSON, not converted: a version of 1e60 made an int
        // of it, undefined (the fuzzer found it).
        const json version = j.value("version", json());
        if (version != json(1) && version != json(2)) {
          r.Fail("version " + version.dump() + ": this reads versions 1 and 2");
        }
        if (j.contains("seed") && !j["seed"].is_number_integer()) r.Fail("seed: not an integer");
        if (!j.contains("bodies") || !j["bodies"].is_array() || j["bodies"].empty()) {
          r.Fail("no bodies");
        }
        for (const json& b : j["bodies"]) {
          if (!b.contains("name") || !b["name"].is_string() || !b.contains("box_half_extents") ||
              !b["box_half_extents"].is_array() || b["box_half_extents"].size() != 3) {
            r.Fail("a body without a name and three box_half_extents");
          }
        }
        for (const char* key : {"platforms", "turntable"}) {
          if (!j.contains(key)) r.Fail(std::string("no '") + key + "'");
        }
        period = r.Number(j, "control_period_s");
        if (period <= 0) r.Fail("control_period_s must be > 0");
        every = std::max(1, int(std::lround(1.0 / (fps * period))));
        header = j;
        n_bodies = j["bodies"].size();
        continue;
      }
      if (j.contains("poses")) {
        const double t = r.Number(j, "t");
        if (t < last_t) r.Fail("t = " + std::to_string(t) + " goes back in time");
        last_t = t;
        const json& p = j["poses"];
        if (!p.is_array() || p.size() != n_bodies) {
          r.Fail("poses: " + std::to_string(p.is_array() ? p.size() : 0) + " poses for " +
                 std::to_string(n_bodies) + " bodies");
        }
        const bool keep = frames_seen++ % every == 0;
        if (!keep) continue;
        for (const json& pose : p) {
          if (!pose.is_array() || pose.size() != 7) r.Fail("a pose is not 7 numbers");
          for (int k = 0; k < 7; ++k) {
            if (!pose[std::size_t(k)].is_number() ||
                !std::isfinite(pose[std::size_t(k)].get<double>())) {
              r.Fail("a pose has a value that is not a finite number");
            }
            const double v = pose[std::size_t(k)].get<double>();
            poses.push_back(k < 3 ? Quantise(v, 1e4) : Quantise(v, 32767.0));
          }
        }
        angle.push_back(r.Float(r.Number(j, "turntable_angle"), "turntable_angle"));
        for (const char* team : {"red", "blue"}) {
          const float nan = std::numeric_limits<float>::quiet_NaN();
          float v[5] = {nan, nan, nan, nan, nan};
          if (j.contains("belief") && j["belief"].contains(team)) {
            const json& b = j["belief"][team];
            if (b.contains("omega") && b["omega"].is_number())
              v[0] = r.Float(b["omega"].get<double>(), "omega");
            // A null standard deviation is an infinite one (no information).
            if (b.contains("omega_std")) {
              v[1] = b["omega_std"].is_number() ? r.Float(b["omega_std"].get<double>(), "omega_std")
                                                : std::numeric_limits<float>::infinity();
            }
            if (b.contains("grasp") && b["grasp"].is_array() && b["grasp"].size() == 3) {
              for (int k = 0; k < 3; ++k)
                v[2 + k] = r.Float(b["grasp"][std::size_t(k)].get<double>(), "grasp");
            }
          }
          belief.insert(belief.end(), v, v + 5);
        }
      } else if (j.contains("event")) {
        json e = {{"t", r.Number(j, "t")}, {"kind", j["event"]}};
        if (j.contains("arm")) e["arm"] = j["arm"];
        if (j.contains("block")) e["block"] = j["block"];
        events.push_back(e);
      } else if (j.contains("skills")) {
        const json& s = j["skills"];
        const std::string team = s.value("team", "");
        if (team != "red" && team != "blue") r.Fail("skills: team is not red or blue");
        policies[team] = s.value("policy", "?");
        for (const json& k : s.value("list", json::array())) {
          const std::string skill = k.value("skill", "");
          const bool ok = k.value("ok", false);
          const std::string failure = k.value("failure", "");
          if (ok && (skill == "place" || skill == "seed_stack")) {
            events.push_back({{"t", r.Number(k, "t_end")},
                              {"kind", "placement"},
                              {"arm", team},
                              {"block", k.value("target", "")}});
          } else if (!ok && failure.find("dropped") != std::string::npos) {
            events.push_back({{"t", r.Number(k, "t_end")},
                              {"kind", "drop"},
                              {"arm", team},
                              {"block", k.value("target", "")}});
          }
        }
      } else if (j.contains("final")) {
        final_score = j["final"];
        events.push_back({{"t", r.Number(final_score, "t")}, {"kind", "final"}});
      } else {
        r.Fail("neither a frame, an event, skills nor the final line");
      }
    } catch (const json::exception& e) {
      r.Fail(std::string("a field of the wrong type: ") + e.what());
    }
  }
  if (r.line == 0) throw BadRequest("replay: " + path + ": empty");
  if (angle.empty()) throw BadRequest("replay: " + path + ": no frames");
  std::stable_sort(events.begin(), events.end(), [](const json& a, const json& b) {
    return a["t"].get<double>() < b["t"].get<double>();
  });
  json packed;
  packed["seed"] = header.value("seed", json(0));
  packed["sensing"] = header.value("sensing", "");
  packed["policies"] = policies;
  packed["frame_dt_s"] = period * every;
  packed["frames"] = angle.size();
  packed["duration_s"] = std::max(last_t, header.value("match_duration_s", last_t));
  json bodies = json::array();
  for (const json& b : header["bodies"]) {
    bodies.push_back({{"name", b["name"]}, {"box_half_extents", b["box_half_extents"]}});
  }
  packed["bodies"] = bodies;
  packed["platforms"] = header["platforms"];
  packed["turntable"] = header["turntable"];
  packed["events"] = events;
  if (!final_score.is_null()) packed["final"] = final_score;
  packed["poses"] = Base64(poses.data(), poses.size() * sizeof(std::int16_t));
  packed["turntable_angle"] = Base64(angle.data(), angle.size() * sizeof(float));
  packed["belief"] = Base64(belief.data(), belief.size() * sizeof(float));
  return packed;
}

std::string ReplayPage(const json& packed) {
  std::string page = Join(viewer_assets::kPageHtml);
  // Inside <script type="application/json">, "</" must not appear.
  std::string data = packed.dump();
  for (std::size_t i = 0; (i = data.find("</", i)) != std::string::npos; i += 3) {
    data.replace(i, 2, "<\\/");
  }
  const auto put = [&page](const std::string& slot, const std::string& content) {
    const std::size_t at = page.find(slot);
    if (at == std::string::npos) throw std::logic_error("the page template has no " + slot);
    page.replace(at, slot.size(), content);
  };
  // The data first: the scripts after it may contain the other markers' text.
  put("/*LYNX_DATA*/", data);
  std::string three = Join(viewer_assets::kThreeJs);
  put("/*LYNX_VIEWER*/", Join(viewer_assets::kPlayerJs));
  put("/*LYNX_THREE*/", three);
  return page;
}

}  // namespace lynxstack::api

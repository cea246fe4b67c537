// libFuzzer target for world and config loading (src/config): the input's first byte picks
// the loader, the rest is the YAML file's text, written to a scratch folder:
//   0: a world (config::LoadWorld, with and without sim options) beside two images: map.pgm,
//      a 20 m x 20 m free room (made once), and fuzz.pgm, the bytes after a line "#image" in
//      the input (so that `image: fuzz.pgm` reaches the image header checks);
//   1: the SLAM config; 2: a mission file (missions/mission.yaml, beside ../slam.yaml, the
//      defaults, for its slam_config key); 3: the simulator's config.
// Sanitizers catch memory and UB errors; the properties below abort on logic errors:
//   - a refusal is an Error with a message and a place;
//   - a loaded config written back (Write*Config) loads again and writes the same text;
//   - a loaded world's start poses, tags and victims are in free space inside the map, and a
//     ray cast from a start pose is finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include "config/mission_config.h"
#include "config/sim_config.h"
#include "config/slam_config.h"
#include "config/world_config.h"
#include "fuzz_files.h"

namespace {

using namespace manifold;

void Check(bool ok) {
  if (!ok) std::abort();
}

void CheckError(const Error& e) { Check(!e.what.empty() && !e.where.empty()); }

// A P5 image of a free square room with a wall around: 400 x 400 pixels.
std::string RoomPgm() {
  constexpr int kSide = 400;
  std::string pgm = "P5\n" + std::to_string(kSide) + " " + std::to_string(kSide) + "\n255\n";
  for (int row = 0; row < kSide; ++row) {
    for (int col = 0; col < kSide; ++col) {
      const bool wall = row < 2 || col < 2 || row >= kSide - 2 || col >= kSide - 2;
      pgm += static_cast<char>(wall ? 0 : 254);
    }
  }
  return pgm;
}

void CheckWorld(const sim::World& w) {
  auto free_inside = [&w](geometry::Point2 p) {
    Check(std::isfinite(p.x) && std::isfinite(p.y) && !w.Occupied(p.x, p.y));
  };
  for (const auto& s : w.start_poses) {
    free_inside(s.pose.translation());
    const double r = w.CastRay(s.pose.translation(), s.pose.theta(), 10.0);
    Check(std::isfinite(r) && r >= 0.0);
  }
  for (const auto& t : w.rfid_tags) free_inside(t.position);
  for (const auto& v : w.victims) free_inside(v.position);
}

void LoadWorlds(std::string_view text) {
  static const bool room = (fuzz::WriteScratch("map.pgm", RoomPgm()), true);
  (void)room;
  const std::size_t mark = text.find("\n#image\n");
  const std::string_view yaml = text.substr(0, mark);
  const std::string_view image =
      mark == std::string_view::npos ? std::string_view() : text.substr(mark + 8);
  fuzz::WriteScratch("fuzz.pgm", image);
  const std::string path = fuzz::WriteScratch("world.yaml", yaml);
  sim::SimOptions options;
  for (sim::SimOptions* o : {static_cast<sim::SimOptions*>(nullptr), &options}) {
    auto world = config::LoadWorld(path, o);
    if (world) {
      CheckWorld(*world);
    } else {
      CheckError(world.error());
    }
  }
}

// Load, write, load again: the second text is the first.
template <typename Load, typename Write>
void RoundTrip(const std::string& path, Load load, Write write) {
  auto loaded = load(path);
  if (!loaded) return CheckError(loaded.error());
  const std::string text = write(*loaded);
  auto again = load(fuzz::WriteScratch("again.yaml", text));
  Check(again.ok());
  Check(write(*again) == text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 4) {
    case 0:
      LoadWorlds(text);
      break;
    case 1:
      RoundTrip(fuzz::WriteScratch("fuzz-slam.yaml", text), config::LoadSlamConfig,
                config::WriteSlamConfig);
      break;
    case 2: {
      static const bool slam =
          (fuzz::WriteScratch("slam.yaml", config::WriteSlamConfig(config::DefaultSlamConfig())),
           true);
      (void)slam;
      std::filesystem::create_directories(fuzz::ScratchDir() / "missions");
      const std::string path = fuzz::WriteScratch("missions/mission.yaml", text);
      RoundTrip(path, config::LoadMissionConfig, config::WriteMissionConfig);
      break;
    }
    default:
      RoundTrip(fuzz::WriteScratch("fuzz-sim.yaml", text), config::LoadSimConfig,
                config::WriteSimConfig);
  }
  return 0;
}

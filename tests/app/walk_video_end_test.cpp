// End to end: the video of a walk that ends early is complete (its frames are drawn on a worker
// thread, so the walk's end must wait for them). Tag [walk].
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <string>

#include "naowalk/lcm_io/channels.hpp"
#include "naowalk/lcm_io/log_reader.hpp"
#include "naowalk/walk_state_t.hpp"
#include "render_test_support.hpp"
#include "walk_test_support.hpp"

using naowalk::testing::Naowalk;
using naowalk::testing::ReadText;
using naowalk::testing::Run;
using naowalk::testing::TempDir;
using naowalk::testing::WalkArgs;

TEST_CASE("A walk that falls still closes a complete video, every cycle's frame in it", "[walk]") {
  TempDir dir("walk-video-fall");
  // The fast walk of the fall test: it falls within two steps.
  const Run run =
      Naowalk(dir, WalkArgs(dir,
                            "--ts 0.3 --td 0.15 --sx 0.06 --width 160 "
                            "--height 120 --fps 25 --video '" +
                                dir.File("walk.mp4") + "' --frames '" + dir.File("frames") + "'"));
  INFO(run.err);
  REQUIRE(run.exit_code == 1);
  CHECK(naowalk::testing::JsonNumber(ReadText(dir.File("summary.json")), "fell") == 1);
  // Each logged cycle offered a frame: 25 fps of its 20 ms holds.
  const auto log = naowalk::lcm_io::ReadLog(dir.File("walk.lcmlog"));
  const auto states =
      naowalk::lcm_io::DecodeChannel<naowalk::walk_state_t>(log, naowalk::lcm_io::kStateChannel);
  REQUIRE(states.size() > 10);
  const int expected =
      static_cast<int>(std::ceil(static_cast<double>(states.size()) * 0.02 * 25 - 1e-6));
  int pngs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.File("frames"))) {
    pngs += entry.path().extension() == ".png" ? 1 : 0;
  }
  CHECK(pngs == expected);
  const std::string probe = naowalk::testing::RunCommand(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
      "-of default=noprint_wrappers=1 '" +
      dir.File("walk.mp4") + "'");
  CHECK_THAT(probe, Catch::Contains("nb_read_frames=" + std::to_string(expected) + "\n"));
}

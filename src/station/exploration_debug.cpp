#include "station/exploration_debug.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>

#include "common/text.h"
#include "exploration/cost_grid.h"
#include "exploration/frontier.h"
#include "exploration/planner.h"
#include "io/image_file.h"
#include "io/map_server.h"

namespace manifold::station {

namespace {

std::string Num(double v) { return FixedDecimals(v, 1); }

}  // namespace

void DebugExploration(const grid::OccupancyGrid& map, const exploration::ExplorerOptions& o,
                      const std::vector<std::optional<geometry::Point2>>& robots,
                      const std::string& prefix,
                      const std::function<void(const std::string&)>& say) {
  const auto cost = exploration::CostGrid::Build(map, o.cost_grid);
  const auto frontiers = exploration::FindFrontiers(cost, o.frontier);
  std::vector<std::optional<exploration::CostMap>> maps;
  for (const auto& p : robots) {
    auto m = p ? exploration::CostMap::Compute(cost, *p, o.plan) : Result<exploration::CostMap>(Error{});
    maps.push_back(m ? std::optional(std::move(*m)) : std::nullopt);
  }
  for (std::size_t f = 0; f < frontiers.size(); ++f) {
    const auto& fr = frontiers[f];
    std::string line = "    frontier " + std::to_string(f) + " size " + Num(fr.size_m) + " at " +
                       Num(fr.centroid_world.x) + "," + Num(fr.centroid_world.y) +
                       (fr.goal_cell ? "" : " NO GOAL CELL") + " cost";
    for (const auto& m : maps) {
      line += ' ';
      line += m && fr.goal_cell ? Num(m->Cost(*fr.goal_cell)) : std::string("-");
    }
    say(line);
  }

  cv::Mat img(cost.height(), cost.width(), CV_8UC3, cv::Scalar(128, 128, 128));
  for (int y = 0; y < cost.height(); ++y) {
    for (int x = 0; x < cost.width(); ++x) {
      const grid::CellIndex c{x, y};
      cv::Vec3b& v = img.at<cv::Vec3b>(cost.height() - 1 - y, x);
      if (cost.State(c) == grid::CellState::kOccupied) {
        v = cv::Vec3b(0, 0, 0);
      } else if (cost.State(c) == grid::CellState::kFree) {
        v = cost.Traversable(c) ? cv::Vec3b(255, 255, 255) : cv::Vec3b(200, 200, 255);
      }
    }
  }
  for (const auto& p : robots) {
    if (!p) continue;
    const grid::CellIndex c = cost.WorldToCell(*p);
    if (c.x < 0 || c.y < 0 || c.x >= cost.width() || c.y >= cost.height()) continue;
    img.at<cv::Vec3b>(cost.height() - 1 - c.y, c.x) = cv::Vec3b(0, 160, 0);
  }
  if (!img.empty()) cv::resize(img, img, cv::Size(), 4, 4, cv::INTER_NEAREST);
  static_cast<void>(io::WritePng(img, prefix + ".png"));
  static_cast<void>(io::WriteMapServer(map, prefix));
}

}  // namespace manifold::station

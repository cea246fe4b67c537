#include "station/report_export.h"

#include <algorithm>
#include <opencv2/core.hpp>

#include "io/atomic_file.h"
#include "io/geojson.h"
#include "io/geotiff.h"
#include "io/image_file.h"
#include "mapping/annotated_map.h"
#include "mapping/jury_layer.h"
#include "mapping/victim_merge.h"

namespace manifold::station {
namespace {

using io::GeoReference;
using io::ReportSummary;

GeoReference GeoOf(const mapping::RasterFrame& f, int epsg) {
  return {f.top_left_world, f.pixel_size_m, epsg};
}

// Records each file's name as it is written; the first failure stops the bundle.
class Writer {
 public:
  Writer(std::string dir, std::vector<std::string>& files) : dir_(std::move(dir)), files_(files) {}

  Status Text(const std::string& name, const std::string& text) {
    return Done(io::WriteFileAtomically(Path(name), text), {name});
  }
  Status Tiff(const std::string& name, const cv::Mat& img, const GeoReference& ref) {
    return Done(io::WriteGeoTiff(img, ref, Path(name)), {name, io::WorldFilePath(name)});
  }
  Status Png(const std::string& name, const cv::Mat& img) {
    return Done(io::WritePng(img, Path(name)), {name});
  }

 private:
  std::string Path(const std::string& name) const { return dir_ + "/" + name; }
  Status Done(Status s, std::vector<std::string> names) {
    if (s) files_.insert(files_.end(), names.begin(), names.end());
    return s;
  }
  std::string dir_;
  std::vector<std::string>& files_;
};

Status WritePictures(Writer& w, const grid::OccupancyGrid& grid, const mapping::ReportInput& in,
                     const mapping::ClearedArea& cleared, const BundleOptions& o) {
  const mapping::RasterFrame frame = mapping::FrameOverGrid(grid, o.pixels_per_m);
  const GeoReference map_ref = GeoOf(frame, o.projected_epsg);
  if (Status s = w.Tiff("map.tif", mapping::RenderTrinaryMap(grid, frame), map_ref); !s) return s;
  const cv::Mat jury = mapping::RenderJuryLayer(grid, cleared.cells, frame);
  if (Status s = w.Tiff("jury.tif", jury, map_ref); !s) return s;
  cv::Mat annotated;
  const mapping::RasterFrame a = mapping::RenderAnnotatedMap(grid, cleared.cells, in, annotated,
                                                             {o.pixels_per_m, o.grid_spacing_m});
  if (Status s = w.Png("annotated.png", annotated); !s) return s;
  return w.Tiff("annotated.tif", annotated, GeoOf(a, o.projected_epsg));
}

Status WriteTexts(Writer& w, const mapping::ReportInput& in) {
  if (Status s = w.Text("victims.txt", io::FormatVictimsTxt(in.victims)); !s) return s;
  if (Status s = w.Text("victims.csv", io::FormatVictimsCsv(in.victims)); !s) return s;
  if (Status s = w.Text("tags.csv", io::FormatTagsCsv(in.tags)); !s) return s;
  if (Status s = w.Text("paths.geojson", io::FormatPathsGeoJson(in.paths)); !s) return s;
  if (Status s = w.Text("victims.geojson", io::FormatVictimsGeoJson(in.victims)); !s) return s;
  return w.Text("tags.geojson", io::FormatTagsGeoJson(in.tags));
}

}  // namespace

std::vector<std::string> ReportBundleFiles() {
  return {"map.tif",       "map.tfw",         "jury.tif",     "jury.tfw",    "annotated.png",
          "annotated.tif", "annotated.tfw",   "victims.txt",  "victims.csv", "tags.csv",
          "paths.geojson", "victims.geojson", "tags.geojson", "report.yaml"};
}

mapping::ClearedArea ClearedAreaOf(const grid::OccupancyGrid& grid,
                                   std::span<const VictimSensorSweep> sweeps,
                                   const mapping::ClearedOptions& options) {
  mapping::ClearedArea all;
  all.cells.assign(grid.cells().size(), 0);
  for (const VictimSensorSweep& s : sweeps) {
    const mapping::ClearedArea one =
        mapping::ComputeClearedArea(grid, s.view, s.world_T_robot, options);
    for (std::size_t i = 0; i < all.cells.size(); ++i) all.cells[i] |= one.cells[i];
  }
  all.cleared_cells = static_cast<std::size_t>(std::count(all.cells.begin(), all.cells.end(), 1));
  all.area_m2 = static_cast<double>(all.cleared_cells) * grid.resolution_m() * grid.resolution_m();
  return all;
}

Result<ReportSummary> WriteReportBundle(const std::string& dir, const grid::OccupancyGrid& grid,
                                        const mapping::ReportInput& input,
                                        std::span<const VictimSensorSweep> sweeps,
                                        const BundleOptions& options) {
  if (!(options.pixels_per_m > 0.0)) return Error{"pixels_per_m must be positive", dir};
  mapping::ReportInput in = input;
  in.victims = mapping::MergeNearbyVictims(in.victims, options.victim_merge_radius_m);
  const mapping::ClearedArea cleared = ClearedAreaOf(grid, sweeps, options.cleared);
  ReportSummary summary;
  summary.info = in.info;
  summary.explored_m2 = mapping::FreeArea(grid);
  summary.cleared_m2 = cleared.area_m2;
  summary.victims_found = in.victims.size();
  summary.rfid_tags = in.tags.size();
  for (const auto& p : in.paths) summary.distance_m.push_back({p.name, mapping::PathLength(p)});
  Writer w(dir, summary.files);
  if (Status s = WritePictures(w, grid, in, cleared, options); !s) return s.error();
  if (Status s = WriteTexts(w, in); !s) return s.error();
  summary.files.push_back("report.yaml");
  if (Status s = io::WriteFileAtomically(dir + "/report.yaml", io::FormatReportYaml(summary)); !s) {
    return s.error();
  }
  return summary;
}

}  // namespace manifold::station

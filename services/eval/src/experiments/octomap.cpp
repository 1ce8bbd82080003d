#include <string>

#include "eval/build_info.hpp"
#include "eval/experiments.hpp"
#include "eval/markdown.hpp"
#include "grid/field_geometry.hpp"
#include "grid/mapping_parameters.hpp"

namespace eval {

namespace {

// Passes of the OctoMap comparison; the fastest counts, so that other work on the machine
// disturbs the ratio less (each pass takes milliseconds).
constexpr int kOctomapPasses = 7;

void defineOctomapMetrics(Report& report) {
  defineMetrics(
      report, "octomap.",
      {{"rays", "",
        "Percept rays inserted per pass (the beams the sensor model drew in the runtime run "
        "with the look-up table)."},
       {"grid_rays_per_s", "rays/s",
        "Rays per second of our beam drawing (GridMapDrawingBeam, MergeCount, UpdateIndex) into "
        "a fresh 5 cm ObstacleGridMap, fastest of seven passes."},
       {"octomap_rays_per_s", "rays/s",
        "Rays per second of OctoMap (OcTree at 5 cm, OctoMap's default sensor model) on the "
        "same rays, fastest of seven passes of the faster of its two ways: frame by frame as "
        "insertPointCloud (KeySets, each voxel once a frame, lazy_eval, one "
        "updateInnerOccupancy) or ray by ray as insertRay."},
       {"octomap_per_ray_rays_per_s", "rays/s",
        "Rays per second of OctoMap ray by ray as insertRay does it (computeRayKeys + "
        "updateNode free, end voxel occupied for obstacle rays, inner nodes updated each "
        "time), fastest of seven passes."},
       {"ratio", "", "Our rays per second over OctoMap's on the same rays in the same run."}});
}

}  // namespace

void runOctomapExperiment(const ExperimentContext& context, const world::Scenario& team,
                          const std::vector<std::uint64_t>& seeds,
                          const std::vector<std::vector<RayFrame>>& rays) {
  defineOctomapMetrics(context.report);
  // The geometry the mapping pipeline used: the carpet at the default resolution.
  const grid::GridMapBase carpet =
      grid::FieldGeometry(team.parameters.field).carpetGrid(grid::MappingParameters{}.resolution);
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const OctomapComparison oc = compareWithOctomap(rays[i], carpet, kOctomapPasses);
    recordMetrics(context.report, "octomap.",
                  {{"rays", static_cast<double>(oc.rays)},
                   {"grid_rays_per_s", oc.gridRaysPerSecond},
                   {"octomap_rays_per_s", oc.octomapRaysPerSecond},
                   {"octomap_per_ray_rays_per_s", oc.octomapPerRayRaysPerSecond},
                   {"ratio", oc.ratio}});
    context.progress.done("OctoMap beside our beams, seed " + std::to_string(seeds[i]) + ": " +
                          std::to_string(oc.rays) + " rays, ratio " + format(oc.ratio, 1));
  }
}

void writeOctomapSection(std::ostream& md, const Report& report, bool timed) {
  md << "### OctoMap beside our beam updates\n\n";
  if (!timed) {
    md << kNotTimed << " (rays per second of both would be the sanitizers').\n\n";
    return;
  }
  tableHeader(md, {"rays per pass", "ours [rays/s]", "OctoMap [rays/s]", "ratio", "target"});
  tableRow(md, {cell(report, "octomap.rays", 0), cell(report, "octomap.grid_rays_per_s", 0),
                cell(report, "octomap.octomap_rays_per_s", 0), cell(report, "octomap.ratio", 1),
                "≥ 10"});
  md << "\nThe same percept rays (the beams the sensor model drew in the 7.1 run with the look-up "
        "table), frame by frame, into a fresh map per pass at 5 cm: ours a 2D ObstacleGridMap, "
        "OctoMap a 3D OcTree with the rays in its first voxel layer, the faster of its two ways "
        "(frame by frame as insertPointCloud: each voxel once a frame, lazy inner nodes; ray by "
        "ray as insertRay: "
     << cell(report, "octomap.octomap_per_ray_rays_per_s", 0)
     << " rays/s). OctoMap does more per ray "
        "(an octree of depth 16, log-odds with clamping and pruning); that is the price of "
        "its generality, and the reason a 2D grid suits a humanoid's ground plane.\n\n";
}

}  // namespace eval

// gridgaze-gaze: one robot's pipeline::GazeStage (thesis 6.3) as a service: take, convert, step,
// convert, write.
//   subscribes  gridgaze/gaze_feed of the robot's mapper (own robot partition): the frame's
//               ObstacleGridMap and GazeFeed, one decision per frame
//               gridgaze/param_request (live parameters: gaze.yaml's keys)
//   publishes   gridgaze/gaze_command  every frame: the head angles and the ranked candidates
//               gridgaze/entropy_map   at --entropy-rate HZ (default 2, the occupancy map's): the
//                                      EntropyGridMap the decision was made on (GRID_ENTROPY,
//                                      bits / kEntropyMapFullScale as UINT8 in one zstd frame,
//                                      dds/entropy_map.hpp), for tools such as gridgaze-view
//               gridgaze/status        once a second (service "gaze")
// Teammates, opponents, the ball and the team coverage come with the feed: the robot's one team
// fusion is its mapper's.
#include <chrono>
#include <iostream>
#include <limits>
#include <optional>

#include "dds/convert.hpp"
#include "dds/entropy_map.hpp"
#include "dds/gaze_command.hpp"
#include "dds/gaze_feed.hpp"
#include "dds/writer.hpp"
#include "pipeline/gaze_stage.hpp"
#include "service/intake.hpp"
#include "service/service_host.hpp"

namespace {

namespace gdds = gridgaze::dds;
namespace service = gridgaze::service;

class GazeEdge {
 public:
  GazeEdge(service::ServiceHost& host, pipeline::GazeStage& stage, double entropyRate)
      : host_(host), stage_(stage), entropyPeriod_(1.0 / entropyRate) {
    host.on(feeds_.dataCondition(), [this] { takeFeeds(); });
  }

 private:
  // A burst of frames (a slow cycle): only the newest is worth a decision.
  void takeFeeds() {
    bool fresh = false;
    const dds_time_t received = dds_time();
    service::takeValidated(feeds_, host_.status(), [&](const auto& sample) {
      if (const gdds::Validation bad = gdds::gridValues(sample->obstacle_map, values_)) {
        host_.status().rejected(std::string(bad->reason), "obstacle_map: " + bad->detail);
        return;
      }
      if (const gdds::Validation bad = gdds::fromDds(*sample, feed_)) {
        host_.status().rejected(std::string(bad->reason), "gaze_feed: " + bad->detail);
        return;
      }
      geometry_ = gdds::gridGeometry(sample->obstacle_map);
      times_ = sample->times;
      times_.gaze_received = received;
      fresh = true;
    });
    if (fresh) {
      decide();
    }
  }

  void decide() {
    const auto started = std::chrono::steady_clock::now();
    const pipeline::GazeOutputs out =
        stage_.step({*geometry_, values_, &feed_,
                     std::chrono::duration<double>(started.time_since_epoch()).count()});
    host_.report(out.rejections);
    if (out.clockRestarted) {
      std::cerr << "gridgaze-gaze robot " << host_.id().robot << ": clock went back to "
                << feed_.time << " s, gaze state restarted\n";
    }
    if (out.decision == nullptr) {
      return;
    }
    auto command = gdds::toDds(*out.decision, host_.id(), feed_.time, sequence_++);
    command->times = times_;
    command->times.gaze_sent = dds_time();
    commandOut_.send(std::move(command));
    publishEntropyMap();
    host_.setSourceTime(feed_.time);
    host_.status().cycle(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  }

  // At the entropy rate by source time; a clock that went back (a restarted world) starts over.
  void publishEntropyMap() {
    const gaze::ActiveGazeControl* control = stage_.control();
    if (control == nullptr ||
        (feed_.time >= lastEntropy_ && feed_.time - lastEntropy_ < entropyPeriod_ - 1e-9)) {
      return;
    }
    lastEntropy_ = feed_.time;
    const gaze::EntropyGridMap& map = control->entropyMap();
    const auto cells = map.cells();
    bits_.resize(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      bits_[i] = cells[i].getValue();
    }
    gdds::entropyCellValues(bits_, entropyValues_);
    entropyOut_.send(gdds::toDds(gridgaze_GRID_ENTROPY, map, entropyValues_, feed_.time, host_.id(),
                                 gridgaze_GRID_ENCODING_UINT8_ZSTD));
  }

  service::ServiceHost& host_;
  pipeline::GazeStage& stage_;
  double entropyPeriod_;  // s
  double lastEntropy_ = -std::numeric_limits<double>::infinity();
  std::vector<float> bits_;
  std::vector<float> entropyValues_;
  gdds::Reader<gridgaze_GazeFeed> feeds_ =
      gdds::makeReader<gdds::TopicId::GazeFeed>(host_.participant());
  gdds::Writer<gridgaze_GazeCommand> commands_ =
      gdds::makeWriter<gdds::TopicId::GazeCommand>(host_.participant());
  // A failed write is tried again at the next cycle, unless a newer command replaced it.
  service::Outbox<gridgaze_GazeCommand> commandOut_{host_, commands_};
  gdds::Writer<gridgaze_Grid> entropyWriter_ =
      gdds::makeWriter<gdds::TopicId::EntropyMap>(host_.participant());
  service::Outbox<gridgaze_Grid> entropyOut_{host_, entropyWriter_};
  std::optional<grid::GridMapBase> geometry_;
  std::vector<float> values_;
  pipeline::GazeFeed feed_;
  gridgaze_FrameTimes times_{};  // of the feed decided on: the mapper's, and when it was taken
  std::uint32_t sequence_ = 0;
};

int run(int argc, char** argv) {
  const service::ServiceOptions options = service::parseServiceOptions(
      argc, argv, "gridgaze-gaze",
      {{"entropy-rate", true, "EntropyGridMap publication rate in Hz (default 2)"}});
  const pipeline::GazeStageParameters parameters = pipeline::loadGazeStageParameters(
      options.config.empty() ? "" : service::configPath(options.config));
  const double entropyRate = options.number("entropy-rate", parameters.entropyRate);
  if (!(entropyRate > 0.0) || entropyRate > 30.0) {
    throw service::UsageError("--entropy-rate must be in (0, 30] Hz");
  }
  pipeline::GazeStage stage(parameters, {options.team, options.robot});
  service::ServiceHost host(options, "gaze", {options.team, options.robot});
  host.serveParameters(stage.parameterTables());
  host.beforeStatus([&] { host.report(stage.statistics()); });
  GazeEdge edge(host, stage, entropyRate);
  std::cerr << "gridgaze-gaze: robot " << options.robot << " of team " << options.team
            << " running\n";
  host.run();
  std::cerr << "gridgaze-gaze: robot " << options.robot << " stopped\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gridgaze::service::serviceMain("gridgaze-gaze", argc, argv, run);
}

// gridgaze-view: a live view of one team in the browser (issue 18 item 1). A read-only DDS
// participant (robot 0 of --team, no writer, readers without a liveliness lease so that they match
// every writer) takes, of every robot of the team (gridgaze/team<T>/robot*):
//   gridgaze/occupancy_map, gridgaze/entropy_map  the maps, drawn over the field's lines
//   gridgaze/gaze_feed     pose estimate, the gaze's ball (own or team), teammates and opponents
//   gridgaze/ball          the robot's own ball model
//   gridgaze/percepts      the camera's field of view (only its corners are kept)
//   gridgaze/gaze_command  the head behaviour, the gaze target and the ranked candidates
//   gridgaze/status        each service's cycles, cycle times, rejections and stats
// and serves, on --bind (default 127.0.0.1) and --port (default 8080; 0 takes a free port), one
// page (view_page.cpp) fed by server-sent events on /events at --update-rate Hz (default 5), and
// /state.json, the same state once (/?settle=N and /settle: see view_page.hpp). cpp-httplib
// serves each connection from a pool of 8 threads, so at most 8 pages stream at a time. It prints
// "gridgaze-view: http://HOST:PORT/" when it listens. Nothing a client sends reaches DDS: the
// server has GET routes only. Under DDS Security it runs with the tools identity (CYCLONEDDS_URI
// with DIR/tools.xml, as gridgaze-inspect). Stops on SIGINT / SIGTERM.
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <thread>

#include "dds/convert.hpp"
#include "dds/entropy_map.hpp"
#include "dds/gaze_feed.hpp"
#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/shutdown.hpp"
#include "dds/waitset.hpp"
#include "service/intake.hpp"
#include "service/options.hpp"
#include "view/event_hub.hpp"
#include "view/view_model.hpp"
#include "view/view_page.hpp"

// Last: <resolv.h>, which it includes, defines the macro _res, a parameter name in Eigen.
#include <httplib.h>

namespace {

namespace gdds = gridgaze::dds;
namespace view = gridgaze::view;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point t) {
  return std::chrono::duration<double>(t.time_since_epoch()).count();
}

// A team-wide reader that matches any writer (a tool asks for no liveliness lease).
template <gdds::TopicId Id>
gdds::Reader<gdds::TopicType_t<Id>> teamReader(gdds::Participant& participant) {
  gdds::ReaderOptions options;
  options.lease = std::nullopt;
  return gdds::makeTeamReader<Id>(participant, options);
}

// The number in query parameter `key`, clamped to [0, 100]; 0 when absent or not a number.
int settleCount(const httplib::Request& req, const std::string& key) {
  if (!req.has_param(key)) {
    return 0;
  }
  int n = 0;
  const std::string text = req.get_param_value(key);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  return ec == std::errc() && end == text.data() + text.size() ? std::clamp(n, 0, 100) : 0;
}

class ViewEdge {
 public:
  explicit ViewEdge(const gridgaze::service::ServiceOptions& options)
      : participant_({.domain = options.domain,
                      .id = {.team = options.team, .robot = 0},
                      .service = "view"}) {
    for (const dds_entity_t condition :
         {statuses_.dataCondition(), occupancy_.dataCondition(), entropy_.dataCondition(),
          feeds_.dataCondition(), balls_.dataCondition(), percepts_.dataCondition(),
          commands_.dataCondition()}) {
      waitset_.attach(condition, 1);
    }
    waitset_.attach(stop_.handle(), 0);
  }

  // Takes samples until a stop signal, publishing a snapshot every `period`.
  void run(view::EventHub& hub, std::chrono::nanoseconds period) {
    auto next = Clock::now();
    for (;;) {
      const auto now = Clock::now();
      if (now >= next) {
        hub.publish(snapshot());
        next = std::max(next + period, now);
      }
      for (const dds_attach_t tag : waitset_.wait(next - Clock::now())) {
        if (tag == 0) {
          return;
        }
      }
      takeAll();
    }
  }

 private:
  template <class Reader, class Use>
  void take(Reader& reader, Use&& use) {
    for (auto& received : reader.take()) {
      if (!received.valid()) {
        continue;
      }
      if (const gdds::Validation bad = gdds::validate(*received.sample)) {
        ++rejected_;
        continue;
      }
      use(*received.sample);
    }
  }

  view::RobotPicture& picture(int robot) {
    view::RobotPicture& p = pictures_[robot];
    p.robot = robot;
    return p;
  }

  void takeGrid(const gridgaze_Grid& sample, const std::string& kind, double fullScale) {
    if (gdds::gridValues(sample, values_)) {
      ++rejected_;
      return;
    }
    auto& map = maps_[{sample.robot, kind}];
    map.version = ++mapVersion_;
    map.json = view::gridJson(gdds::gridGeometry(sample), values_, sample.source_time, fullScale);
    picture(sample.robot);
  }

  void takeAll() {
    const double arrival = seconds(Clock::now());
    take(statuses_, [&](const gridgaze_ServiceStatus& s) {
      auto& entry = services_[{s.robot, std::string(s.service)}];
      entry.meter.add(s.cycles, arrival);
      entry.json = view::statusJson(s, entry.meter.rate());
      if (std::string_view(s.service) == "world") {
        worldTime_ = s.source_time;
      }
    });
    take(occupancy_, [&](const gridgaze_Grid& s) { takeGrid(s, "occupancy", 1.0); });
    take(entropy_,
         [&](const gridgaze_Grid& s) { takeGrid(s, "entropy", gdds::kEntropyMapFullScale); });
    take(feeds_, [&](const gridgaze_GazeFeed& s) {
      view::takeFeed(s, picture(s.robot));
      worldTime_ = std::isnan(worldTime_) ? s.source_time : std::max(worldTime_, s.source_time);
    });
    take(balls_, [&](const gridgaze_BallModel& s) { view::takeBall(s, picture(s.robot)); });
    take(percepts_, [&](const gridgaze_Percepts& s) { view::takePercepts(s, picture(s.robot)); });
    take(commands_, [&](const gridgaze_GazeCommand& s) { view::takeCommand(s, picture(s.robot)); });
  }

  std::shared_ptr<const view::Snapshot> snapshot() {
    auto s = std::make_shared<view::Snapshot>();
    s->sequence = ++sequence_;
    std::string robots;
    for (const auto& [robot, p] : pictures_) {
      robots += robots.empty() ? "" : ",";
      robots += view::robotJson(p);
    }
    std::string services;
    for (const auto& [key, entry] : services_) {
      services += services.empty() ? "" : ",";
      services += entry.json;
    }
    s->dynamicJson = "{\"sequence\":" + std::to_string(s->sequence) +
                     ",\"time\":" + view::jsonNumber(worldTime_) +
                     ",\"rejected\":" + std::to_string(rejected_) + ",\"robots\":[" + robots +
                     "],\"services\":[" + services + "]}";
    s->maps = maps_;
    return s;
  }

  struct ServiceEntry {
    view::RateMeter meter;
    std::string json;
  };

  gdds::Participant participant_;
  gdds::Reader<gridgaze_ServiceStatus> statuses_ = teamReader<gdds::TopicId::Status>(participant_);
  gdds::Reader<gridgaze_Grid> occupancy_ = teamReader<gdds::TopicId::OccupancyMap>(participant_);
  gdds::Reader<gridgaze_Grid> entropy_ = teamReader<gdds::TopicId::EntropyMap>(participant_);
  gdds::Reader<gridgaze_GazeFeed> feeds_ = teamReader<gdds::TopicId::GazeFeed>(participant_);
  gdds::Reader<gridgaze_BallModel> balls_ = teamReader<gdds::TopicId::Ball>(participant_);
  gdds::Reader<gridgaze_Percepts> percepts_ = teamReader<gdds::TopicId::Percepts>(participant_);
  gdds::Reader<gridgaze_GazeCommand> commands_ =
      teamReader<gdds::TopicId::GazeCommand>(participant_);
  gdds::GuardCondition stop_{participant_};
  gdds::StopOnSignal stopOnSignal_{stop_};
  gdds::WaitSet waitset_{participant_};
  std::map<int, view::RobotPicture> pictures_;
  std::map<std::pair<int, std::string>, view::Snapshot::Map> maps_;
  std::map<std::pair<int, std::string>, ServiceEntry> services_;
  std::vector<float> values_;
  std::uint64_t mapVersion_ = 0;
  std::uint64_t sequence_ = 0;
  std::uint64_t rejected_ = 0;
  double worldTime_ = std::numeric_limits<double>::quiet_NaN();
};

int run(int argc, char** argv) {
  using gridgaze::service::UsageError;
  const gridgaze::service::ServiceOptions options = gridgaze::service::parseServiceOptions(
      argc, argv, "gridgaze-view",
      {{"bind", true, "address to serve on (default 127.0.0.1: this machine only)"},
       {"port", true, "TCP port (default 8080; 0: any free port, printed)"},
       {"update-rate", true, "page updates per second, 0.5 to 30 (default 5)"}},
      {.team = true, .robot = false, .config = false, .domain = true});
  const std::string bind = options.value("bind").value_or("127.0.0.1");
  const auto port = options.integer("port", 8080, 0, 65535);
  const double rate = options.number("update-rate", 5.0, 0.5, 30.0);
  const auto period = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(1.0 / rate));

  ViewEdge edge(options);
  view::EventHub hub;
  const std::string field = view::fieldJson(grid::FieldGeometry{});
  const int periodMs = static_cast<int>(std::lround(1e3 / rate));
  httplib::Server server;
  server.Get("/", [&](const httplib::Request& req, httplib::Response& res) {
    res.set_content(view::pageHtml(options.team, field, periodMs, settleCount(req, "settle")),
                    "text/html; charset=utf-8");
  });
  // The end of a page's loading for headless browsers (view_page.hpp): answers after `events`
  // more snapshots, at most 10 s.
  server.Get("/settle", [&](const httplib::Request& req, httplib::Response& res) {
    const auto until = Clock::now() + std::chrono::seconds(10);
    const auto first = hub.latest();
    std::uint64_t sequence = first ? first->sequence : 0;
    for (int n = settleCount(req, "events"); n > 0 && Clock::now() < until; --n) {
      const auto next = hub.waitNewer(sequence, std::chrono::milliseconds(2000));
      if (next == nullptr) {
        break;
      }
      sequence = next->sequence;
    }
    res.set_content("/* settled */", "text/javascript");
  });
  server.Get("/state.json", [&](const httplib::Request&, httplib::Response& res) {
    std::map<std::pair<int, std::string>, std::uint64_t> seen;
    const auto snapshot = hub.latest();
    res.set_content(snapshot ? view::eventJson(*snapshot, seen) : "{}", "application/json");
  });
  server.Get("/events", [&](const httplib::Request&, httplib::Response& res) {
    res.set_header("Cache-Control", "no-cache");
    // Per connection: the newest snapshot sent and the maps it has, so that a map goes once.
    auto seen = std::make_shared<std::map<std::pair<int, std::string>, std::uint64_t>>();
    auto last = std::make_shared<std::uint64_t>(0);
    res.set_chunked_content_provider(
        "text/event-stream", [&hub, seen, last](std::size_t, httplib::DataSink& sink) {
          const auto snapshot = hub.waitNewer(*last, std::chrono::seconds(1));
          if (hub.closed()) {
            sink.done();
            return false;
          }
          // A comment line every second without news keeps proxies and the browser patient.
          const std::string event =
              snapshot ? "data: " + view::eventJson(*snapshot, *seen) + "\n\n" : ": idle\n\n";
          if (snapshot) {
            *last = snapshot->sequence;
          }
          return sink.write(event.data(), event.size());
        });
  });
  const int bound =
      port == 0 ? server.bind_to_any_port(bind)
                : (server.bind_to_port(bind, static_cast<int>(port)) ? static_cast<int>(port) : -1);
  if (bound < 0) {
    std::cerr << "gridgaze-view: cannot listen on " << bind << ":" << port
              << " (in use, or not an address of this machine)\n";
    return 1;
  }
  std::thread http([&] { server.listen_after_bind(); });
  std::cout << "gridgaze-view: http://" << bind << ":" << bound << "/ (team " << options.team
            << ", domain " << options.domain << ")" << std::endl;
  edge.run(hub, period);
  hub.close();
  server.stop();
  http.join();
  std::cerr << "gridgaze-view: stopped\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gridgaze::service::serviceMain("gridgaze-view", argc, argv, run);
}

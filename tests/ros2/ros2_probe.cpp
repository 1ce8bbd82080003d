// gridgaze_ros2_probe: a DDS program written against ROS 2's own message definitions
// (ros2_messages.idl, nothing of gridgaze's IDL or libraries), reading what RViz2 reads of a team:
// rt/team<T>/robot<R>/map with the QoS of RViz2's map display (reliable, transient local) and
// rt/tf with tf2_ros' listener QoS (reliable, volatile, keep last 100). Prints one MAP line per
// robot (its first map, every cell) and one TF line per transform; exits 0 once it has a map of
// every robot and --transforms transforms of each robot's base_link, 1 at the timeout.
// Usage: gridgaze_ros2_probe DOMAIN TEAM ROBOTS TRANSFORMS TIMEOUT_S  (CYCLONEDDS_URI: transport)
#include <dds/dds.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "ros2_messages.h"

namespace {

dds_entity_t checked(dds_entity_t e, const char* what) {
  if (e < 0) {
    std::fprintf(stderr, "gridgaze_ros2_probe: %s: %s\n", what, dds_strretcode(e));
    std::exit(2);
  }
  return e;
}

dds_entity_t makeReader(dds_entity_t participant, const dds_topic_descriptor_t* type,
                        const std::string& name, dds_durability_kind_t durability, int depth) {
  const dds_entity_t topic =
      checked(dds_create_topic(participant, type, name.c_str(), nullptr, nullptr), name.c_str());
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, durability);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, depth);
  const dds_entity_t reader =
      checked(dds_create_reader(participant, topic, qos, nullptr), "reader");
  dds_delete_qos(qos);
  return reader;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: gridgaze_ros2_probe DOMAIN TEAM ROBOTS TRANSFORMS TIMEOUT_S\n");
    return 2;
  }
  const auto domain = static_cast<dds_domainid_t>(std::strtoul(argv[1], nullptr, 10));
  const int team = std::atoi(argv[2]);
  const int robots = std::atoi(argv[3]);
  const int wanted = std::atoi(argv[4]);
  const double timeout = std::atof(argv[5]);
  const dds_entity_t participant =
      checked(dds_create_participant(domain, nullptr, nullptr), "participant");
  std::vector<dds_entity_t> maps;
  for (int r = 1; r <= robots; ++r) {
    maps.push_back(
        makeReader(participant, &nav_msgs_msg_dds__OccupancyGrid__desc,
                   "rt/team" + std::to_string(team) + "/robot" + std::to_string(r) + "/map",
                   DDS_DURABILITY_TRANSIENT_LOCAL, 5));
  }
  const dds_entity_t tf = makeReader(participant, &tf2_msgs_msg_dds__TFMessage__desc, "rt/tf",
                                     DDS_DURABILITY_VOLATILE, 100);
  std::vector<bool> haveMap(static_cast<std::size_t>(robots), false);
  std::map<std::string, int> transforms;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  const auto done = [&] {
    for (int r = 1; r <= robots; ++r) {
      const std::string child =
          "team" + std::to_string(team) + "/robot" + std::to_string(r) + "/base_link";
      if (!haveMap[static_cast<std::size_t>(r - 1)] || transforms[child] < wanted) {
        return false;
      }
    }
    return true;
  };
  const dds_entity_t waitset = checked(dds_create_waitset(participant), "waitset");
  for (const dds_entity_t reader : maps) {
    dds_waitset_attach(waitset,
                       checked(dds_create_readcondition(reader, DDS_ANY_STATE), "condition"), 0);
  }
  dds_waitset_attach(waitset, checked(dds_create_readcondition(tf, DDS_ANY_STATE), "condition"), 0);
  while (!done() && std::chrono::steady_clock::now() < deadline) {
    dds_waitset_wait(waitset, nullptr, 0, DDS_MSECS(200));
    for (int r = 1; r <= robots; ++r) {
      void* samples[1] = {nullptr};
      dds_sample_info_t info;
      while (dds_take(maps[static_cast<std::size_t>(r - 1)], samples, &info, 1, 1) > 0) {
        const auto* m = static_cast<const nav_msgs_msg_dds__OccupancyGrid_*>(samples[0]);
        if (info.valid_data && !haveMap[static_cast<std::size_t>(r - 1)]) {
          haveMap[static_cast<std::size_t>(r - 1)] = true;
          std::printf("MAP %d %d %u %s %.9g %u %u %.9g %.9g %.9g %.9g %u", r, m->header.stamp.sec,
                      m->header.stamp.nanosec, m->header.frame_id,
                      static_cast<double>(m->info.resolution), m->info.width, m->info.height,
                      m->info.origin.position.x, m->info.origin.position.y,
                      m->info.origin.orientation.z, m->info.origin.orientation.w, m->data._length);
          for (std::uint32_t i = 0; i < m->data._length; ++i) {
            std::printf(" %d", static_cast<int>(m->data._buffer[i]));
          }
          std::printf("\n");
        }
        dds_return_loan(maps[static_cast<std::size_t>(r - 1)], samples, 1);
        samples[0] = nullptr;
      }
    }
    void* samples[1] = {nullptr};
    dds_sample_info_t info;
    while (dds_take(tf, samples, &info, 1, 1) > 0) {
      const auto* message = static_cast<const tf2_msgs_msg_dds__TFMessage_*>(samples[0]);
      if (info.valid_data) {
        for (std::uint32_t i = 0; i < message->transforms._length; ++i) {
          const auto& t = message->transforms._buffer[i];
          ++transforms[t.child_frame_id];
          std::printf("TF %s %s %d %u %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                      t.header.frame_id, t.child_frame_id, t.header.stamp.sec,
                      t.header.stamp.nanosec, t.transform.translation.x, t.transform.translation.y,
                      t.transform.translation.z, t.transform.rotation.x, t.transform.rotation.y,
                      t.transform.rotation.z, t.transform.rotation.w);
        }
      }
      dds_return_loan(tf, samples, 1);
      samples[0] = nullptr;
    }
  }
  const bool complete = done();
  std::fflush(stdout);
  dds_delete(participant);
  return complete ? 0 : 1;
}

// Several "hosts" on one machine for the multi-host test (issue 17 item 6): one network
// namespace per robot (gg17-<pid>-r<N>, interface gg17-v<N>, 10.217.0.<N>/24) on one bridge
// (gg17-br, in namespace gg17-<pid>-lan, so that nothing is made in the machine's own namespace),
// each robot's egress limited by tbf; services/run-team --hosts builds the same. Needs root and
// iproute2; everything made is deleted by the destructor, and namespaces of an earlier run that
// was killed (its pid gone) are deleted by the constructor.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gridgaze::test {

class RobotLan {
 public:
  // Why a multi-host test cannot run here (not root, no `ip`, namespaces refused), or nothing.
  static std::optional<std::string> unavailable();

  // `rate`: tbf rate of each robot's egress, e.g. "1mbit".
  RobotLan(int robots, const std::string& rate);
  ~RobotLan();
  RobotLan(const RobotLan&) = delete;
  RobotLan& operator=(const RobotLan&) = delete;

  std::string robotNamespace(int robot) const;
  static std::string interfaceOf(int robot);  // inside the robot's namespace
  // `argv` run inside robot `robot`'s namespace with `env` ("NAME=value") added.
  std::vector<std::string> inRobot(int robot, const std::vector<std::string>& env,
                                   const std::vector<std::string>& argv) const;
  // Moves the calling thread into robot `robot`'s namespace: sockets it (and Cyclone's threads
  // it starts) opens from now on are that robot's.
  void enter(int robot) const;
  // Bytes robot `robot` has sent on its link (its interface's tx_bytes).
  std::uint64_t txBytes(int robot) const;
  // The bridge side of robot `robot`'s link down or up: its interface loses its carrier, as a
  // robot out of the WiFi's range.
  void setLink(int robot, bool up) const;

 private:
  void removeAll() const;

  int robots_;
  std::string prefix_;
  std::string lan_;
};

}  // namespace gridgaze::test

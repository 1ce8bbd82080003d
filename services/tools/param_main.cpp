// gridgaze-param: sets one parameter of one robot's service while it runs (the GUI parameters
// of thesis tables 6.1 and 6.2), over DDS:
//   publishes   gridgaze/param_request  (partition of the addressed robot)
//   subscribes  gridgaze/param_reply    and prints the reply: accepted with the value now in
//               effect, or refused with the reason.
// Usage: gridgaze-param --team T --robot R [--domain D] --service mapper|gaze NAME VALUE
// Exit status: 0 accepted, 1 refused, 2 usage error or no reply within --timeout seconds.
#include <unistd.h>

#include <chrono>
#include <iostream>
#include <random>
#include <string>

#include "dds/reader.hpp"
#include "dds/sample.hpp"
#include "dds/waitset.hpp"
#include "dds/writer.hpp"
#include "service/options.hpp"

namespace {

namespace gdds = gridgaze::dds;
using Clock = std::chrono::steady_clock;

struct Arguments {
  std::uint16_t team = 1;
  std::uint16_t robot = 1;
  std::uint32_t domain = 0;
  std::string service;
  std::string name;
  std::string value;
  double timeout = 10.0;
};

Arguments parse(int argc, char** argv) {
  gridgaze::service::CommandLineSpec spec;
  spec.program = "gridgaze-param";
  spec.synopsis = "--team T --robot R [--domain D] [--timeout S] --service mapper|gaze NAME VALUE";
  spec.flags = {{"service", true, "the robot's service: mapper or gaze"},
                {"timeout", true, "seconds to wait for the reply, up to 600 (default 10)"}};
  spec.maxPositional = 2;
  spec.epilogue = "Exit status: 0 accepted, 1 refused, 2 usage error or no reply in time.\n";
  const gridgaze::service::ServiceOptions options = gridgaze::service::parseServiceOptions(
      argc, argv, spec, {.team = true, .robot = true, .config = false, .domain = true});
  Arguments a;
  a.team = options.team;
  a.robot = options.robot;
  a.domain = options.domain;
  a.service = options.value("service").value_or("");
  if (a.service != "mapper" && a.service != "gaze") {
    throw gridgaze::service::UsageError("gridgaze-param: --service must be mapper or gaze");
  }
  a.timeout = options.number("timeout", a.timeout, 0.1, 600.0);
  if (options.positional().size() != 2) {
    throw gridgaze::service::UsageError("gridgaze-param: need a parameter NAME and a VALUE\n" +
                                        gridgaze::service::usageText(spec));
  }
  a.name = options.positional()[0];
  a.value = options.positional()[1];
  return a;
}

int run(const Arguments& a) {
  gdds::Participant participant(
      {.domain = a.domain, .id = {.team = a.team, .robot = a.robot}, .service = "param"});
  auto requests = gdds::makeWriter<gdds::TopicId::ParamRequest>(participant);
  auto replies = gdds::makeReader<gdds::TopicId::ParamReply>(participant);
  const auto timeout =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(a.timeout));
  const auto deadline = Clock::now() + timeout;
  // The service must have matched our request writer, or a reliable volatile request is lost.
  // Its reply writer may still be discovering our reply reader, so the request is repeated
  // (same id) every second until a reply comes; the service answers a repeat without applying
  // it again.
  if (!requests.waitForReaders(1, timeout)) {
    std::cerr << "gridgaze-param: no " << a.service << " of robot " << a.robot << " (team "
              << a.team << ", domain " << a.domain << ") answered discovery\n";
    return 2;
  }
  std::random_device random;
  const std::uint32_t requestId = random();
  const std::string requester = "gridgaze-param:" + std::to_string(getpid());
  gdds::Sample<gridgaze_ParamRequest> request;
  request->team = a.team;
  request->robot = a.robot;
  request->request_id = requestId;
  gdds::assignString(request->requester, requester);
  gdds::assignString(request->service, a.service);
  gdds::assignString(request->name, a.name);
  gdds::assignString(request->value, a.value);
  requests.write(*request);

  gdds::WaitSet waitset(participant);
  waitset.attach(replies.dataCondition(), 1);
  auto nextSend = Clock::now() + std::chrono::seconds(1);
  while (Clock::now() < deadline) {
    if (Clock::now() >= nextSend) {
      requests.write(*request);
      nextSend += std::chrono::seconds(1);
    }
    waitset.wait(std::min(deadline, nextSend) - Clock::now());
    for (auto& received : replies.take()) {
      if (!received.valid()) {
        continue;
      }
      const gridgaze_ParamReply& reply = *received.sample;
      if (reply.request_id != requestId || gdds::stringOf(reply.requester) != requester) {
        continue;
      }
      if (reply.accepted) {
        std::cout << "accepted: " << a.service << " robot " << a.robot << " "
                  << gdds::stringOf(reply.name) << " = " << gdds::stringOf(reply.value) << "\n";
        return 0;
      }
      std::cout << "refused: " << gdds::stringOf(reply.message) << " (still "
                << gdds::stringOf(reply.value) << ")\n";
      return 1;
    }
  }
  std::cerr << "gridgaze-param: no reply within " << a.timeout << " s\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Arguments arguments;
  try {
    arguments = parse(argc, argv);
  } catch (const gridgaze::service::InformationRequested& e) {
    std::cout << e.what();
    return 0;
  } catch (const gridgaze::service::UsageError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  try {
    return run(arguments);
  } catch (const std::exception& e) {
    std::cerr << "gridgaze-param: " << e.what() << "\n";
    return 2;
  }
}

// Live parameters (tables 6.1, 6.2 were GUI parameters in the thesis): answers
// gridgaze/param_request samples addressed to this robot's service by validating and applying
// them through the service's ParameterTable, and replies on gridgaze/param_reply either way.
#pragma once

#include <string>

#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "grid/parameter_table.hpp"
#include "service/status.hpp"

namespace gridgaze::service {

class ParameterService {
 public:
  ParameterService(dds::Participant& participant, std::string service, grid::ParameterTable& table,
                   StatusReporter& status);

  // For the service's waitset.
  dds_entity_t condition() const { return requests_.dataCondition(); }
  // Handles every pending request; returns how many changed a parameter.
  int handle(double now);

 private:
  dds::Reader<gridgaze_ParamRequest> requests_;
  dds::Writer<gridgaze_ParamReply> replies_;
  std::string service_;
  grid::ParameterTable& table_;
  StatusReporter& status_;
  // The last request answered, so that a repeated request gets the same reply again.
  std::string lastRequester_;
  std::uint32_t lastRequestId_ = 0;
  bool lastAccepted_ = false;
  std::string lastMessage_;
};

}  // namespace gridgaze::service

// Live parameters (tables 6.1, 6.2 were GUI parameters in the thesis): answers
// gridgaze/param_request samples addressed to this robot's service by validating and applying
// them through the service's ParameterTable, and replies on gridgaze/param_reply either way.
#pragma once

#include <string>
#include <vector>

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
  // A service with several tables (the mapper's mapping and team keys): a name is looked up in
  // each in turn; the names of the tables must not overlap.
  ParameterService(dds::Participant& participant, std::string service,
                   std::vector<grid::ParameterTable*> tables, StatusReporter& status);

  // For the service's waitset.
  dds_entity_t condition() const { return requests_.dataCondition(); }
  // Handles every pending request; returns how many changed a parameter.
  int handle(double now);

 private:
  dds::Reader<gridgaze_ParamRequest> requests_;
  dds::Writer<gridgaze_ParamReply> replies_;
  std::string service_;
  grid::ParameterTable& tableOf(const std::string& name);

  std::vector<grid::ParameterTable*> tables_;
  StatusReporter& status_;
  // The last request answered, so that a repeated request gets the same reply again.
  std::string lastRequester_;
  std::uint32_t lastRequestId_ = 0;
  bool lastAccepted_ = false;
  std::string lastMessage_;
};

}  // namespace gridgaze::service

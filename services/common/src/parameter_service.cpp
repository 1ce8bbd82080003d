#include "service/parameter_service.hpp"

#include <iostream>

#include "dds/sample.hpp"

namespace gridgaze::service {

ParameterService::ParameterService(dds::Participant& participant, std::string service,
                                   grid::ParameterTable& table, StatusReporter& status)
    : ParameterService(participant, std::move(service), std::vector<grid::ParameterTable*>{&table},
                       status) {}

ParameterService::ParameterService(dds::Participant& participant, std::string service,
                                   std::vector<grid::ParameterTable*> tables,
                                   StatusReporter& status)
    : requests_(dds::makeReader<dds::TopicId::ParamRequest>(participant)),
      replies_(dds::makeWriter<dds::TopicId::ParamReply>(participant)),
      service_(std::move(service)),
      tables_(std::move(tables)),
      status_(status) {}

grid::ParameterTable& ParameterService::tableOf(const std::string& name) {
  for (grid::ParameterTable* table : tables_) {
    if (table->contains(name)) {
      return *table;
    }
  }
  return *tables_.front();  // refuses the unknown name with its own message
}

int ParameterService::handle(double now) {
  int changed = 0;
  for (auto& received : requests_.take()) {
    if (!received.valid()) {
      continue;
    }
    const gridgaze_ParamRequest& request = *received.sample;
    if (dds::stringOf(request.service) != service_) {
      continue;  // addressed to the robot's other service
    }
    const std::string name(dds::stringOf(request.name));
    const std::string value(dds::stringOf(request.value));
    const std::string requester(dds::stringOf(request.requester));
    const bool repeat = requester == lastRequester_ && request.request_id == lastRequestId_;
    std::optional<std::string> error;
    if (repeat) {
      if (!lastAccepted_) {
        error = lastMessage_;
      }
    } else {
      error = tableOf(name).setFromString(name, value);
      lastRequester_ = requester;
      lastRequestId_ = request.request_id;
      lastAccepted_ = !error;
      lastMessage_ = error.value_or("");
    }
    dds::Sample<gridgaze_ParamReply> reply;
    reply->team = request.team;
    reply->robot = request.robot;
    reply->request_id = request.request_id;
    dds::assignString(reply->requester, dds::stringOf(request.requester));
    dds::assignString(reply->service, service_);
    dds::assignString(reply->name, name);
    reply->accepted = !error;
    dds::assignString(reply->value, tableOf(name).valueText(name).value_or(""));
    dds::assignString(reply->message, error.value_or(""));
    replies_.write(*reply);
    if (repeat) {
      continue;
    }
    if (error) {
      status_.rejected("parameter_refused", *error);
    } else {
      ++changed;
      status_.parameterChanged(now, name, value);
      std::cerr << "gridgaze-" << service_ << " robot " << request.robot << ": " << name << " = "
                << value << "\n";
    }
  }
  return changed;
}

}  // namespace gridgaze::service

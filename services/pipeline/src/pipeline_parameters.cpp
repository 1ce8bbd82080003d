#include "pipeline/pipeline_parameters.hpp"

#include "grid/yaml_parameters.hpp"

namespace pipeline {

MappingStageParameters loadMappingStageParameters(const std::string& mappingYaml,
                                                  const std::string& teamYaml) {
  MappingStageParameters p;
  if (!mappingYaml.empty()) {
    grid::ParameterTable table = grid::mappingParameterTable(p.mapping);
    grid::loadParameterFile(table, mappingYaml, "mapping");
  }
  if (!teamYaml.empty()) {
    grid::ParameterTable table = team::teamParameterTable(p.team);
    grid::loadParameterFile(table, teamYaml);
  }
  return p;
}

GazeStageParameters loadGazeStageParameters(const std::string& gazeYaml) {
  GazeStageParameters p;
  if (!gazeYaml.empty()) {
    p.gaze = gaze::loadGazeParameters(gazeYaml);
  }
  return p;
}

}  // namespace pipeline

#pragma once
// One calibration stage of one pass (SPEC section 8, calibrate/calibration_stages.hpp):
// the bounded least-squares search over simulations of its tests (calibrate/optimiser.hpp),
// its path of evaluations, and the sensitivity of its targets at the optimum.
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "calibrate/calibration_config.hpp"
#include "calibrate/evaluator.hpp"
#include "core/message_log.hpp"
#include "model/material.hpp"

namespace demcrete {

// a target quantity and a parameter as text, in their units
std::string quantityText(const std::string& name, double v);
std::string parameterText(const std::string& key, double v);

// named numbers as a JSON object
nlohmann::ordered_json numbersJson(const std::map<std::string, double>& m);

// `current` moves to the stage's result; returns the stage's record (calibration.json)
nlohmann::ordered_json runStage(StageKind k, int pass, const CalibrationConfig& c,
                                Evaluator& evaluator, Material& current, const MessageLog& log);

}  // namespace demcrete

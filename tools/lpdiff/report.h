// Text output of lpdiff: the help text (with every formula) and the metrics table.
#pragma once
#include "metrics/compare.h"
#include <iosfwd>
#include <string>

namespace lpdiff {

void printUsage(std::ostream& out, const std::string& optionTable);
void printMetrics(std::ostream& out, const std::string& nameA, const std::string& nameB, const lp::ImageMetrics& m);
void printBiasResult(std::ostream& out, const lp::BiasTestResult& result);

}  // namespace lpdiff

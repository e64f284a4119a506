// The processor's model name, for `knot bench` (its figures mean little
// without it: the precise/float ratio differs between AMD and Intel cores).
#pragma once

#include <string>
#include <string_view>

namespace knot::cli {

// The first "model name" line of a /proc/cpuinfo text, its value trimmed
// ("AMD EPYC 7B13"); "unknown" when there is none or it is empty.
std::string cpu_model_from(std::string_view cpuinfo);

// cpu_model_from(/proc/cpuinfo), or "unknown" when it cannot be read.
std::string cpu_model();

} // namespace knot::cli

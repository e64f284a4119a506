// Lookups over the interpolation table (interp.hpp).
#include "splines/interp.hpp"

namespace knot {

namespace {

constexpr InterpInfo kUnknown{Interp::count,     "unknown",        "not a kind", SegmentShape::hold,
                              TangentRule::none, KeyNumbers::none, false};

// "a, b or c" of the names of the rows that pass `keep`.
template <class Keep> std::string name_list(Keep keep) {
    int total = 0;
    for (const InterpInfo& k : kInterps)
        total += keep(k) ? 1 : 0;
    std::string s;
    int n = 0;
    for (const InterpInfo& k : kInterps) {
        if (!keep(k)) continue;
        ++n;
        if (n > 1) s += n == total ? " or " : ", ";
        s += k.name;
    }
    return s;
}

} // namespace

const InterpInfo& interp_info(Interp interp) {
    const auto i = static_cast<int>(interp);
    return i >= 0 && i < kInterpCount ? kInterps[i] : kUnknown;
}

const char* interp_name(Interp interp) {
    return interp_info(interp).name;
}

bool interp_from_name(std::string_view name, Interp& out) {
    for (const InterpInfo& k : kInterps)
        if (name == k.name) {
            out = k.kind;
            return true;
        }
    return false;
}

std::string interp_name_list() {
    return name_list([](const InterpInfo&) { return true; });
}

std::string interp_numbers_list() {
    return name_list([](const InterpInfo& k) { return k.numbers != KeyNumbers::none; });
}

} // namespace knot

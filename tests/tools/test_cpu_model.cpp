// cpu_model_from: the first "model name" of a /proc/cpuinfo text, trimmed, or
// "unknown", on texts shaped like those of x86 and ARM Linux.
#include "tools/cpu_model.hpp"

#include <doctest/doctest.h>

using knot::cli::cpu_model_from;

TEST_CASE("cpu_model_from: the first model name line, trimmed") {
    const char* x86 = "processor\t: 0\nvendor_id\t: AuthenticAMD\ncpu family\t: 25\nmodel\t\t: 1\n"
                      "model name\t: AMD EPYC 7B13 64-Core Processor  \nstepping\t: 1\n\n"
                      "processor\t: 1\nmodel name\t: something else\n";
    CHECK(cpu_model_from(x86) == "AMD EPYC 7B13 64-Core Processor");
    CHECK(cpu_model_from("model name : Intel(R) Xeon(R) CPU @ 2.20GHz\r\n") ==
          "Intel(R) Xeon(R) CPU @ 2.20GHz");
    CHECK(cpu_model_from("model name\t: AMD EPYC") == "AMD EPYC"); // no final newline
}

TEST_CASE("cpu_model_from: unknown without a model name, or with an empty one") {
    CHECK(cpu_model_from("") == "unknown");
    // ARM Linux names the parts, not the model.
    CHECK(cpu_model_from(
              "processor\t: 0\nBogoMIPS\t: 50.00\nCPU implementer\t: 0x41\nCPU part\t: 0xd0c\n") ==
          "unknown");
    CHECK(cpu_model_from("model name\t:   \n") == "unknown");
    CHECK(cpu_model_from("model\t\t: 1\nmodel names: x\n") == "unknown"); // neither is "model name"
}

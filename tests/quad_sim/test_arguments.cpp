// apps/quad_sim/io/arguments.hpp: the one grammar of every quad_sim command.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "io/arguments.hpp"
#include "io/errors.hpp"

using namespace quadsmc::sim;

namespace {

const OptionSyntax kOptions[] = {{"out", false, "PATH"}, {"resume", true, ""}, {nullptr, false, ""}};

std::string refusal(const std::vector<std::string>& args) {
  try {
    parse_command_line(args, "quad_sim test", kOptions);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("An option's value follows it or an '='", "[quad_sim][arguments]") {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--out", "a.csv"}, std::vector<std::string>{"--out=a.csv"}}) {
    const CommandLine line = parse_command_line(args, "quad_sim test", kOptions);
    REQUIRE(line.find("out") != nullptr);
    CHECK(line.find("out")->value == "a.csv");
    CHECK(line.positional.empty());
  }
  CHECK(parse_command_line({"--out=a=b"}, "quad_sim test", kOptions).find("out")->value == "a=b");
  CHECK(parse_command_line({"--out="}, "quad_sim test", kOptions).find("out")->value.empty());
}

TEST_CASE("Flags, positional arguments and --help", "[quad_sim][arguments]") {
  const CommandLine line = parse_command_line({"x.toml", "--resume", "-h", "y"}, "quad_sim test", kOptions);
  CHECK(line.help);
  REQUIRE(line.find("resume") != nullptr);
  CHECK_FALSE(line.find("resume")->has_value);
  CHECK(line.find("out") == nullptr);
  CHECK(line.positional == std::vector<std::string>{"x.toml", "y"});
  CHECK(parse_command_line({"--resume=no"}, "quad_sim test", kOptions).find("resume")->value == "no");
  CHECK(parse_command_line({"--"}, "quad_sim test", kOptions).positional == std::vector<std::string>{"--"});
}

TEST_CASE("Unknown, repeated and valueless options are refused by name", "[quad_sim][arguments]") {
  CHECK(refusal({"--nope"}) == "--nope: unknown option of quad_sim test (see quad_sim test --help)");
  CHECK(refusal({"--out", "a", "--out=b"}) == "--out: given twice (each option at most once)");
  CHECK(refusal({"--resume", "--resume"}) == "--resume: given twice (each option at most once)");
  CHECK(refusal({"--out"}) == "--out: missing value (PATH)");
  CHECK(refusal({std::string("--") + std::string(100, 'x')})
            .rfind("--" + std::string(57, 'x') + "...: unknown option", 0) == 0);
  CHECK(refusal({"--out", "--resume"}).empty());  // the next argument is the value, whatever it looks like
}

// Settings: defaults, overrides, round trip through to_toml, and the errors a user sees.
#include <catch2/catch.hpp>

#include "io/settings.hpp"
#include "mesh/error.hpp"

using Catch::Matchers::Contains;
using flapwing::io::Settings;

TEST_CASE("settings: defaults, document values and overrides", "[unit]") {
  const Settings s =
      Settings::parse("[flow]\nmach = 0.02\nreynolds = 30000\n", "case.cgns",
                      {"output.checkpoint_keep=12", "output.prefix=run1", "flow.mach=0.03"});
  CHECK(s.real("flow.mach") == 0.03);         // override wins
  CHECK(s.real("flow.reynolds") == 30000.0);  // integer accepted for a real
  CHECK(s.integer("output.checkpoint_keep") == 12);
  CHECK(s.text("output.prefix") == "run1");  // bare word for a string key
  CHECK(s.real("flow.prandtl") == 0.72);     // schema default
  CHECK(s.text("flow.viscosity") == "constant");
}

TEST_CASE("settings: to_toml round trips every value exactly", "[unit]") {
  const Settings a =
      Settings::parse("case.title = \"wing \\\"A\\\"\"\n[flow]\nmach = 0.1234567890123457\n", "x",
                      {"partition.max_imbalance=0.05"});
  const Settings b = Settings::parse(a.to_toml(), "y");
  CHECK(a.to_toml() == b.to_toml());
  CHECK(b.real("flow.mach") == 0.1234567890123457);
  CHECK(b.text("case.title") == "wing \"A\"");
  CHECK(b.real("partition.max_imbalance") == 0.05);
}

TEST_CASE("settings: errors name the key and the value", "[unit]") {
  CHECK_THROWS_WITH(
      Settings::parse("[flow]\nmahc = 0.1\n", "case.cgns"),
      Contains("case.cgns: unknown setting 'flow.mahc'") && Contains("did you mean 'flow.mach'"));
  CHECK_THROWS_WITH(Settings::parse("[flwo]\nmach = 0.1\n", "case.cgns"),
                    Contains("unknown setting 'flwo'"));
  CHECK_THROWS_WITH(Settings::parse("[flow]\nmach = \"fast\"\n", "case.cgns"),
                    Contains("setting 'flow.mach' must be a number"));
  CHECK_THROWS_WITH(Settings::parse("[flow]\nmach = -1.0\n", "case.cgns"),
                    Contains("flow.mach' = -1.0 is out of range"));
  CHECK_THROWS_WITH(Settings::parse("[output]\ncheckpoint_keep = 2.5\n", "case.cgns"),
                    Contains("'output.checkpoint_keep' must be an integer"));
  CHECK_THROWS_WITH(Settings::parse("[flow]\nviscosity = \"sometimes\"\n", "case.cgns"),
                    Contains("\"sometimes\" is not one of: constant, sutherland, inviscid"));
  CHECK_THROWS_WITH(
      Settings::parse("[numerics]\nimplicit = \"scalar\"\n", "case.cgns"),
      Contains("numerics.implicit") && Contains("\"scalar\" is not one of: block, diagonal"));
  CHECK(Settings::parse("[numerics]\nimplicit = \"diagonal\"\n", "case.cgns")
            .text("numerics.implicit") == "diagonal");
  // The stagnation floor, Anderson depth and AF-ADI factor order (numerics.ur_stagnation,
  // numerics.anderson_depth, numerics.sweep_order).
  CHECK(Settings::parse("", "case.cgns").real("numerics.ur_stagnation") == 0.0);
  CHECK(Settings::parse("", "case.cgns").integer("numerics.anderson_depth") == 3);
  CHECK(Settings::parse("", "case.cgns").text("numerics.sweep_order") == "ijk");
  // Impermeable walls are opt-in (numerics.impermeable_walls; closed domains need them).
  CHECK_FALSE(Settings::parse("", "case.cgns").flag("numerics.impermeable_walls"));
  CHECK(Settings::parse("", "case.cgns", {"numerics.impermeable_walls=true"})
            .flag("numerics.impermeable_walls"));
  // The residual norm (numerics.residual_norm): plain by default, scaled or an error.
  CHECK(Settings::parse("", "case.cgns").text("numerics.residual_norm") == "plain");
  CHECK(Settings::parse("[numerics]\nresidual_norm = \"scaled\"\n", "case.cgns")
            .text("numerics.residual_norm") == "scaled");
  CHECK_THROWS_WITH(Settings::parse("[numerics]\nresidual_norm = \"l2\"\n", "case.cgns"),
                    Contains("numerics.residual_norm") && Contains("\"l2\" is not one of"));
  CHECK_THROWS(Settings::parse("", "case.cgns", {"numerics.sweep_order=\"iij\""}));
  CHECK_THROWS(Settings::parse("", "case.cgns", {"numerics.anderson_depth=-1"}));
  // The Ur of the far-field characteristics (numerics.far_field_ur).
  CHECK(Settings::parse("", "case.cgns").text("numerics.far_field_ur") == "dissipation");
  CHECK(Settings::parse("", "case.cgns", {"numerics.far_field_ur=\"pseudo\""})
            .text("numerics.far_field_ur") == "pseudo");
  CHECK_THROWS(Settings::parse("", "case.cgns", {"numerics.far_field_ur=\"steady\""}));
  // The pseudo-time unsteady floor's length (numerics.unsteady_floor_length).
  CHECK(Settings::parse("", "case.cgns").real("numerics.unsteady_floor_length") == 0.5);
  CHECK_THROWS_WITH(Settings::parse("", "case.cgns", {"numerics.unsteady_floor_length=0"}),
                    Contains("numerics.unsteady_floor_length' = 0.0 is out of range"));
  CHECK_THROWS_WITH(Settings::parse("[numerics]\nunsteady_floor_length = \"short\"\n", "x"),
                    Contains("setting 'numerics.unsteady_floor_length' must be a number"));
  CHECK(Settings::parse("", "case.cgns", {"numerics.unsteady_floor_length=0.2"})
            .real("numerics.unsteady_floor_length") == 0.2);
  // The viscous radius's weight in the local time steps (numerics.viscous_time_step_weight).
  CHECK(Settings::parse("", "case.cgns").real("numerics.viscous_time_step_weight") == 0.5);
  CHECK_THROWS_WITH(Settings::parse("[numerics]\nviscous_time_step_weight = 0.0\n", "case.cgns"),
                    Contains("numerics.viscous_time_step_weight' = 0.0 is out of range"));
  CHECK(Settings::parse("", "case.cgns", {"numerics.viscous_time_step_weight=1"})
            .real("numerics.viscous_time_step_weight") == 1.0);
  CHECK_THROWS_WITH(Settings::parse("", "case.cgns", {"flow.mach"}),
                    Contains("expected section.key=value"));
  CHECK_THROWS_WITH(Settings::parse("", "case.cgns", {"flow.mach=abc"}),
                    Contains("--set flow.mach=abc: setting 'flow.mach' must be a number"));
  CHECK_THROWS_WITH(Settings::parse("", "case.cgns", {"flow.speed=3"}),
                    Contains("unknown setting 'flow.speed'"));
  CHECK_THROWS_WITH(Settings::parse("[flow\nmach = 1", "case.cgns"),
                    Contains("case.cgns:1:") && Contains("invalid TOML"));
}

TEST_CASE("settings: lists of strings and numbers (output.fields, output.phases)", "[unit]") {
  const Settings d = Settings::parse("", "x");
  CHECK(d.texts("output.fields").empty());  // default: the volume output as before
  CHECK(d.reals("output.phases").empty());
  const Settings s = Settings::parse("[output]\nphases = [0.25, 0.5, 1]\n", "case.cgns",
                                     {"output.fields=vorticity,mach"});
  CHECK(s.texts("output.fields") == std::vector<std::string>{"vorticity", "mach"});
  CHECK(s.reals("output.phases") == std::vector<double>{0.25, 0.5, 1.0});
  const Settings b = Settings::parse(s.to_toml(), "y");  // round trip
  CHECK(b.texts("output.fields") == s.texts("output.fields"));
  CHECK(b.reals("output.phases") == s.reals("output.phases"));
  CHECK(Settings::parse("", "x", {"output.fields=[\"q_criterion\"]"}).texts("output.fields") ==
        std::vector<std::string>{"q_criterion"});
  CHECK_THROWS_WITH(Settings::parse("", "x", {"output.fields=vorticity,pressure"}),
                    Contains("output.fields") && Contains("\"pressure\" is not one of"));
  CHECK_THROWS_WITH(Settings::parse("[output]\nphases = [0.5, 1.5]\n", "c.cgns"),
                    Contains("c.cgns") && Contains("output.phases") && Contains("1.5") &&
                        Contains("out of range"));
  CHECK_THROWS_WITH(Settings::parse("[output]\nphases = 0.5\n", "c.cgns"),
                    Contains("output.phases") && Contains("must be an array of numbers"));
  CHECK_THROWS_WITH(Settings::parse("[output]\nfields = [\"mach\", 3]\n", "c.cgns"),
                    Contains("output.fields") && Contains("must be an array of strings"));
}

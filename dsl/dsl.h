// The content language's public header: one declarative, scripting-free language for every kind
// of content (machine, world, hud, scenario). Text -> AST (dsl_syntax.h) -> schema check
// (dsl_schema.h) -> typed description (dsl_desc.h), with compiler-style diagnostics (dsl_diag.h).
//
// ---------------------------------------------------------------------------------------------
// Loading content
//   hudsim::dsl::Session session;                 // owns sources, diagnostics, parsed files
//   hudsim::dsl::ContentTree tree;
//   bool ok = hudsim::dsl::load_scenario(session, "content/scenarios/default.scenario", tree);
//   if (!ok) std::fputs(session.diags.render_text().c_str(), stderr);
// load_machine / load_world / load_hud do the same for one kind. Imports are followed (relative
// to the importing file; cycles are errors E019). Everything is SI after loading.
//
// ---------------------------------------------------------------------------------------------
// Adding a section to a kind (the schema framework; one file dsl/schema_<section>.cpp each)
//
// 1. Declare the section as a table. Each key says its form, type/dimension, cardinality,
//    default and one-line doc. Forms:
//      prop("size", number(dims::length), "doc")              size = 0.2 m
//      entry("mark", {label("value", any_quantity())}, "doc") mark 0.2 m
//      block("body", {label("name", name())}, body_section, "doc")   body chassis { ... }
//      .required() / .many() / .defaults("0.1 m") / .with_when() / .optional_block()
//    Types: number(dim), any_quantity(), integer(), boolean(), text(), path(), colour(),
//    one_of({"a","b"}), name(), signal(), vec(n, dim), range(dim), any_range(), condition(),
//    list_of(type); number(...).between(lo, hi) / .at_least(lo) (bounds in SI).
// 2. Write a lowering function that reads the checked block into your desc struct. Getters
//    return SI values (or the key's default when absent) and mark entries as read:
//      number, integer, boolean, text, path, colour, range, vector, names, expr,
//      child(key) -> Block, all(key) -> std::vector<Block>, label_text(i), label_number(i),
//      when() (the `when` condition), error(range, message) for semantic errors (E029).
// 3. Register it with a static bool (the library is linked whole, so registration always runs).
//
// Worked example: a hypothetical `lights` section of a machine (desc in dsl/desc_lights.h).
//
//   // dsl/schema_lights.cpp
//   #include "dsl/dsl.h"
//   namespace hudsim::dsl {
//   namespace {
//   const Section lamp_section{"lamp", "One lamp.", {
//       prop("at", vec(3, dims::length), "position on the body").required(),
//       prop("power", number(dims::power).at_least(0.0), "electrical power").defaults("55 W"),
//       prop("color", colour(), "light colour").defaults("white"),
//   }};
//   const Section lights_section{"lights", "Lamps of the machine.", {
//       block("lamp", {label("name", name(), "lamp name")}, lamp_section, "a lamp").many(),
//   }};
//   void lower_lights(Block& root, MachineDesc& m) {
//     for (Block lamp : root.child("lights").all("lamp")) {
//       LampDesc d;
//       d.name = lamp.label_text(0);
//       auto at = lamp.vector("at");            // SI, checked to be 3 lengths
//       d.p_BL = {at[0], at[1], at[2]};
//       d.power = lamp.number("power");         // W (default 55 W)
//       d.rgb = lamp.colour("color");
//       if (d.power > 1000) lamp.error(lamp.where("power"), "a lamp above 1 kW");
//       m.lights.push_back(d);
//     }
//   }
//   const bool registered = register_schema<MachineDesc>("lights", "Lamps.",
//       {block("lights", {}, lights_section, "the machine's lamps")}, &lower_lights);
//   }  // namespace
//   }  // namespace hudsim::dsl
//
// which accepts, inside `machine "tractor" { ... }`:
//   lights {
//     lamp left { at = (1.2, 0.6, 1.9) m  power = 60 W }
//   }
// and reports, without any code of yours:
//   unknown keys (E012, with "did you mean" and the list of expected keys), missing required
//   keys (E013), duplicates (E014), wrong types (E015), dimension mismatches naming both
//   dimensions (E011), values outside bounds (E025) and entries your lowering never read (E017).
// The reference (dsl/REFERENCE.md, target `dsl_reference`) is generated from the same tables.
// ---------------------------------------------------------------------------------------------
#pragma once

#include "dsl/dsl_desc.h"
#include "dsl/dsl_diag.h"
#include "dsl/dsl_schema.h"
#include "dsl/dsl_session.h"
#include "dsl/dsl_syntax.h"
#include "dsl/dsl_units.h"

// lynxstack bench ocp: the interception benchmark (Ipopt cold and warm,
// NLopt SLSQP from the same starting points), printed as a table or JSON.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "command.h"
#include "lynxstack/ocp/interception_benchmark.h"
#include "lynxstack/ocp/other_arm_benchmark.h"
#include "lynxstack/ocp/point_to_point.h"

namespace lynxstack::app {
namespace {

nlohmann::ordered_json ToJson(const ocp::Quantiles& q) {
  return {{"median", q.median}, {"p90", q.p90}, {"p99", q.p99}, {"max", q.max}};
}

nlohmann::ordered_json ToJson(const ocp::SolverStats& s, bool warm) {
  nlohmann::ordered_json j = {
      {"success_rate", s.success_rate}, {"succeeded", s.succeeded}, {"cold_ms", ToJson(s.cold_ms)}};
  if (warm) j["warm_ms"] = ToJson(s.warm_ms);
  j["iterations"] = ToJson(s.iterations);
  if (warm) j["warm_iterations"] = ToJson(s.warm_iterations);
  j["refined_fraction"] = s.refined_fraction;
  return j;
}

nlohmann::ordered_json ToJson(const ocp::PointToPointSolverStats& s) {
  nlohmann::ordered_json j = ToJson(static_cast<const ocp::SolverStats&>(s), false);
  j["duration_s"] = ToJson(s.duration_s);
  j["least_clearance_m"] = s.least_clearance_m;
  j["widest_corridor_m"] = s.widest_corridor_m;
  j["closed_form"] = s.closed_form;
  return j;
}

nlohmann::ordered_json ToJson(const ocp::OtherArmSolverStats& s) {
  return {{"attempted", s.attempted},
          {"solved_alone", s.solved_alone},
          {"solved_with", s.solved_with},
          {"blocked", s.blocked},
          {"alone_ms", ToJson(s.alone_ms)},
          {"with_ms", ToJson(s.with_ms)},
          {"ratio", ToJson(s.ratio)},
          {"alone_iterations", ToJson(s.alone_iterations)},
          {"with_iterations", ToJson(s.with_iterations)}};
}

}  // namespace

void RegisterBenchCommand(CLI::App& app, Action& action) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks run from the command line");
  bench->require_subcommand(1);
  RegisterBenchMatchCommand(*bench, action);
  RegisterBenchForecastCommand(*bench, action);
  CLI::App* cmd = bench->add_subcommand(
      "ocp",
      "Interception problems: lynxstack's Ipopt planner (cold, and warm 20 ms later with "
      "a perturbed prediction) against NLopt's SLSQP on the same NLP from the same start; "
      "then as many point-to-point moves between the course's places: Ipopt alone, the "
      "planner's default (the closed form, Ipopt when it fails) and SLSQP; then both "
      "planners on the same draws alone and keeping clear of a forecast-like occupancy "
      "of the other arm, side by side");
  struct Flags {
    int problems = 200;
    std::uint64_t seed = 1;
    bool json = false;
    std::string hessian = "forward", solves_csv;
  };
  auto f = std::make_shared<Flags>();
  cmd->add_option("--problems", f->problems, "number of seeded problems")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--seed", f->seed, "seed")->capture_default_str();
  cmd->add_flag("--json", f->json, "print JSON");
  cmd->add_option("--solves-csv", f->solves_csv,
                  "also write every successful solve's time: problem,solver,start,ms");
  cmd->add_option("--hessian", f->hessian,
                  "Ipopt's Hessian: central differences of the exact gradient, or L-BFGS")
      ->check(CLI::IsMember({"difference", "forward", "lbfgs"}))
      ->capture_default_str();
  cmd->callback([&action, f] {
    action = [f] {
      ocp::InterceptionOptions options;
      options.trajectory.hessian = f->hessian == "lbfgs" ? ocp::HessianMode::kLimitedMemory
                                   : f->hessian == "forward"
                                       ? ocp::HessianMode::kForwardDifferenceOfGradient
                                       : ocp::HessianMode::kCentralDifferenceOfGradient;
      const ocp::InterceptionBenchmarkResult r =
          ocp::RunInterceptionBenchmark(f->problems, f->seed, options);
      ocp::TrajectorySettings p2p_settings = ocp::PointToPointOptions{}.trajectory;
      p2p_settings.hessian = options.trajectory.hessian;
      const ocp::PointToPointBenchmarkResult p2p =
          ocp::RunPointToPointBenchmark(f->problems, f->seed, p2p_settings);
      const ocp::OtherArmBenchmarkResult other =
          ocp::RunOtherArmBenchmark(f->problems, f->seed, options, p2p_settings);
      if (!f->solves_csv.empty()) {
        std::ofstream out(f->solves_csv);
        if (!out) throw std::runtime_error(f->solves_csv + ": cannot be written");
        out << "problem,solver,start,ms\n";
        const auto rows = [&out](const char* problem, const char* solver, const char* start,
                                 const std::vector<double>& ms) {
          for (const double v : ms)
            out << problem << "," << solver << "," << start << "," << v << "\n";
        };
        rows("interception", "ipopt", "cold", r.ipopt.cold_samples_ms);
        rows("interception", "ipopt", "warm", r.ipopt.warm_samples_ms);
        rows("interception", "slsqp", "cold", r.slsqp.cold_samples_ms);
        rows("point_to_point", "ipopt", "cold", p2p.ipopt.cold_samples_ms);
        rows("point_to_point", "closed_form_first", "cold", p2p.closed_form.cold_samples_ms);
        rows("point_to_point", "slsqp", "cold", p2p.slsqp.cold_samples_ms);
        if (!out) throw std::runtime_error(f->solves_csv + ": write failed");
      }
      if (f->json) {
        nlohmann::ordered_json j;
        j["problems"] = r.problems;
        j["hessian"] = f->hessian;
        j["feasible"] = r.feasible;
        j["no_start"] = r.no_start;
        j["ipopt"] = ToJson(r.ipopt, true);
        j["ipopt"]["warm_succeeded"] = r.warm_succeeded;
        j["slsqp"] = ToJson(r.slsqp, false);
        j["point_to_point"] = {{"problems", p2p.problems},
                               {"feasible", p2p.feasible},
                               {"no_start", p2p.no_start},
                               {"ipopt", ToJson(p2p.ipopt)},
                               {"closed_form_first", ToJson(p2p.closed_form)},
                               {"slsqp", ToJson(p2p.slsqp)},
                               {"duration_ratio", ToJson(p2p.duration_ratio)},
                               {"duration_ratio_max", p2p.duration_ratio.max},
                               {"objective_ratio", ToJson(p2p.objective_ratio)}};
        j["other_arm"] = {{"problems", other.problems},
                          {"capsules_per_step", other.capsules_per_step},
                          {"steps", other.steps},
                          {"no_other_arm", other.no_other_arm},
                          {"interception", ToJson(other.interception)},
                          {"point_to_point", ToJson(other.point_to_point)}};
        std::cout << j.dump(2) << "\n";
      } else {
        std::printf("%d problems, %d with a reachable start, %d feasible (solved by either)\n",
                    r.problems, r.problems - r.no_start, r.feasible);
        std::printf("%-7s %8s %28s %28s %22s\n", "solver", "success", "cold ms (median/p90/p99)",
                    "warm ms (median/p90/p99)", "iterations (med/p90)");
        for (const auto& [name, s] : {std::pair{"ipopt", r.ipopt}, std::pair{"slsqp", r.slsqp}}) {
          std::printf("%-7s %7.1f%% %10.2f %8.2f %8.2f", name, 100 * s.success_rate,
                      s.cold_ms.median, s.cold_ms.p90, s.cold_ms.p99);
          if (std::string(name) == "ipopt") {
            std::printf(" %10.2f %8.2f %8.2f", s.warm_ms.median, s.warm_ms.p90, s.warm_ms.p99);
          } else {
            std::printf(" %28s", "-");
          }
          std::printf(" %10.0f %10.0f\n", s.iterations.median, s.iterations.p90);
        }
        std::printf(
            "ipopt warm iterations median %.0f, p90 %.0f; refined by the check pass: "
            "ipopt %.1f%%, slsqp %.1f%% (Hessian: %s)\n",
            r.ipopt.warm_iterations.median, r.ipopt.warm_iterations.p90,
            100 * r.ipopt.refined_fraction, 100 * r.slsqp.refined_fraction, f->hessian.c_str());
        std::printf(
            "\npoint-to-point: %d problems, %d with reachable ends, %d feasible (solved by "
            "any)\n",
            p2p.problems, p2p.problems - p2p.no_start, p2p.feasible);
        std::printf("%-12s %8s %32s %14s %8s %6s %10s %9s %7s\n", "solver", "success",
                    "ms (median/p90/p99/max)", "iter (med/p90)", "refined", "closed", "duration s",
                    "lowest mm", "wide mm");
        for (const auto& [name, s] :
             {std::pair{"ipopt", p2p.ipopt}, std::pair{"closed+ipopt", p2p.closed_form},
              std::pair{"slsqp", p2p.slsqp}}) {
          std::printf(
              "%-12s %7.1f%% %8.2f %7.2f %7.2f %7.2f %6.0f %7.0f %7.1f%% %6d %10.3f %9.1f %7.1f\n",
              name, 100 * s.success_rate, s.cold_ms.median, s.cold_ms.p90, s.cold_ms.p99,
              s.cold_ms.max, s.iterations.median, s.iterations.p90, 100 * s.refined_fraction,
              s.closed_form, s.duration_s.median, 1e3 * s.least_clearance_m,
              1e3 * s.widest_corridor_m);
        }
        std::printf(
            "closed+ipopt over ipopt, paired: plan duration median %.3f, p90 %.3f, max %.3f; "
            "objective median %.3f, p90 %.3f\n",
            p2p.duration_ratio.median, p2p.duration_ratio.p90, p2p.duration_ratio.max,
            p2p.objective_ratio.median, p2p.objective_ratio.p90);
        std::printf(
            "\nthe other arm's occupancy (%d capsules x %d steps), cold solves side by side: "
            "%d problems\n",
            other.capsules_per_step, other.steps, other.problems);
        std::printf("%-15s %9s %8s %8s %8s %22s %22s\n", "planner", "attempted", "alone", "with",
                    "blocked", "ms alone (med/p90)", "ms with (med/p90)");
        for (const auto& [name, s] : {std::pair{"interception", other.interception},
                                      std::pair{"point-to-point", other.point_to_point}}) {
          std::printf("%-15s %9d %8d %8d %8d %11.2f %10.2f %11.2f %10.2f\n", name, s.attempted,
                      s.solved_alone, s.solved_with, s.blocked, s.alone_ms.median, s.alone_ms.p90,
                      s.with_ms.median, s.with_ms.p90);
          std::printf(
              "%-15s with / alone, paired: median %.2f, p90 %.2f, max %.2f; Ipopt iterations "
              "alone median %.0f, p90 %.0f, with %.0f, %.0f\n",
              "", s.ratio.median, s.ratio.p90, s.ratio.max, s.alone_iterations.median,
              s.alone_iterations.p90, s.with_iterations.median, s.with_iterations.p90);
        }
      }
      return kExitOk;
    };
  });
}

}  // namespace lynxstack::app

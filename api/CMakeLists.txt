# lynxstack::api: the library's entry points as the command and the Python
# package call them, so that both give the same result for the same input:
# requests by name (the policies, the sensing, the fault) with every value
# checked, and the results as the JSON the command prints and the package
# returns.
lynxstack_add_module(NAME api
  SOURCES
    json.cc
    team_policy.cc
    match_request.cc
    match_json.cc
    bench_match_json.cc
    calibrate.cc
    trials_batch.cc
    forecast_bench.cc
  PUBLIC lynxstack::trials lynxstack::estimators nlohmann_json::nlohmann_json)

# lynxstack::match: where the simulator meets two policies, and the one
# place that does: a match one tick at a time (MatchSession), a whole match
# (PlayMatch), many seeded matches and their summaries (match_series), and
# the policies a match can field, by name (policy_factory).
lynxstack_add_module(NAME match
  SOURCES
    policy_factory.cc
    match_options.cc
    match_session.cc
    match.cc
    match_series.cc
    other_arm_record.cc
    world_statistics.cc
  PUBLIC lynxstack::sim lynxstack::control lynxstack::team
  PRIVATE nlohmann_json::nlohmann_json)

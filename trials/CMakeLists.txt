# lynxstack::trials: batches of seeded trials (the seed report's four tests
# and the interception sweep), each trial in a worker process of its own,
# with CSV rows per trial and a Table 1 summary (lynxstack trials).
lynxstack_add_module(NAME trials
  SOURCES
    trial_settings.cc
    trial_row.cc
    shard_settings.cc
    run_trial.cc
    worker_pool.cc
    trial_summary.cc
    progress.cc
  PUBLIC lynxstack::match nlohmann_json::nlohmann_json)

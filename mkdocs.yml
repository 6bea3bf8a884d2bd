site_name: defix_sumo
site_description: DeFIX on SUMO — detect where a learned driving agent fails and fix it with RL
repo_url: https://github.com/defix-sumo/defix_sumo
docs_dir: docs
site_dir: site
strict: true
theme:
  name: mkdocs
nav:
  - Overview: index.md
  - Architecture: architecture.md
  - Scenarios and route XML: scenarios.md
  - Sensors (the raster camera): sensors.md
  - Stage 1 data set: dataset.md
  - Stage 2 (mine, minis, RL): stage2.md
  - The DeFIX agent: defix.md
  - Replay and MCAP logs: replay.md
  - Configuration: configuration.md
  - When input is wrong: errors.md
  - Results: results.md
  - Benchmarks: benchmarks.md
  - Scaling out: scaling.md
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

tasp_core_module(NAME batch
  SOURCES src/batch_file.cpp src/run_record.cpp src/pool.cpp src/report.cpp src/report_series.cpp
          src/slurm.cpp
  DEPENDS common scene project
  PRIVATE_LIBS yaml-cpp nlohmann_json::nlohmann_json)

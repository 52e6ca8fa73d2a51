find_package(nlohmann_json 3 REQUIRED)

# envelope.cpp: sampling and checking envelopes; refine.cpp: a skill's CIP
# (head, skill, tail) refined in a world state; process.cpp and protocol.cpp:
# external skills over the JSON protocol (docs/skill-protocol.md).
tasp_core_module(NAME skills
  SOURCES src/envelope.cpp src/refine.cpp src/process.cpp src/protocol.cpp
  DEPENDS common scene collision motion
  PRIVATE_LIBS nlohmann_json::nlohmann_json)

# The layers of core/, bottom first, and the directories of each (README "Layout and design").
# A directory's files include headers of their own layer and of the layers below, never above;
# within a layer the directories include each other without a cycle. core/CMakeLists.txt makes one
# static library of each layer that sees only those headers (a wrong-way include does not
# compile); tests/layers/check_layers.cmake (ctest layers.one_way) checks every include line.
set(VIZIR_CORE_LAYERS base geometry scenario guidance runs)
# Numbers, time, the Earth, reference frames, atomic files.
set(VIZIR_CORE_LAYER_base util math io time earth frames)
# Telemetry files (CCSDS and CSV readers, interpolation), the orbit, the camera and its image
# motion, the routes on the ground.
set(VIZIR_CORE_LAYER_geometry telemetry orbit imaging route)
# The scenario: its plain data, file format and validation.
set(VIZIR_CORE_LAYER_scenario mission)
# Attitude guidance laws, rigid-body dynamics, disturbances, the closed loop.
set(VIZIR_CORE_LAYER_guidance dynamics disturbance control guidance)
# What the commands and the window run: the replay beside the plan, simulation, the mission plan,
# targets' opportunities and the plan from them, interchange files (CZML, KML).
set(VIZIR_CORE_LAYER_runs replay simulation planning opportunity interchange)

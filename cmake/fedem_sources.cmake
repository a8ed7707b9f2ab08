# The source lists of the package's libraries, relative to the package root: the core (one list per
# folder of src/core: the folders are the engine's parts) and the loaders. CMakeLists.txt builds them;
# test/fuzz/ builds them again with clang and the sanitizers.
set(FEDEM_CORE_CONTACT
  src/core/contact/material.cc
  src/core/contact/spin_mode.cc)
set(FEDEM_CORE_GEOMETRY
  src/core/geometry/triangle_mesh.cc
  src/core/geometry/mesh_surface.cc)
set(FEDEM_CORE_DEM
  src/core/dem/particles.cc
  src/core/dem/neighbor_list.cc
  src/core/dem/surface_neighbor_list.cc
  src/core/dem/dem_system.cc
  src/core/dem/dem_lists.cc
  src/core/dem/dem_forces.cc
  src/core/dem/thread_partition.cc
  src/core/dem/half_kicks.cc
  src/core/dem/pair_batch.cc
  src/core/dem/dem_state_file.cc)
set(FEDEM_CORE_BED
  src/core/bed/bed_generation.cc
  src/core/bed/consolidation.cc
  src/core/bed/bed_file.cc)
set(FEDEM_CORE_TERRAIN
  src/core/terrain/terrain_factory.cc
  src/core/terrain/rigid_terrain.cc
  src/core/terrain/wong_reece.cc
  src/core/terrain/wong_reece_terrain.cc
  src/core/terrain/dem_terrain.cc)
set(FEDEM_CORE_RIG
  src/core/rig/wheel.cc
  src/core/rig/wheel_simulation.cc
  src/core/rig/scene_config.cc
  src/core/rig/state_file.cc)
set(FEDEM_CORE_LAB
  src/core/lab/bevameter.cc)
set(FEDEM_CORE_SOURCES src/core/error.cc src/core/engine_build.cc src/core/read_file.cc
  ${FEDEM_CORE_CONTACT} ${FEDEM_CORE_GEOMETRY} ${FEDEM_CORE_DEM} ${FEDEM_CORE_BED} ${FEDEM_CORE_TERRAIN}
  ${FEDEM_CORE_RIG} ${FEDEM_CORE_LAB})

set(FEDEM_IO_SOURCES
  src/io/yaml_reader.cc
  src/io/scene_yaml.cc
  src/io/config_reference.cc
  src/io/data_paths.cc
  src/io/stl_reader.cc
  src/io/urdf_wheel.cc
  src/io/particle_text.cc
  src/io/vtk_writer.cc
  src/io/vtk_series.cc
  src/io/bed_maker.cc)

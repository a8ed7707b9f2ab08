# The source lists of the package's libraries and of their unit tests, relative to the package root:
# the core (one list per folder of src/core: the folders are the engine's parts) and the loaders.
# CMakeLists.txt builds them; test/fuzz/ builds them again with clang and the sanitizers.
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
  src/core/rig/state_file.cc
  src/core/rig/checkpoint.cc
  src/core/rig/run_profile.cc)
set(FEDEM_CORE_LAB
  src/core/lab/bevameter.cc)
set(FEDEM_CORE_SOURCES src/core/error.cc src/core/engine_build.cc src/core/read_file.cc
  src/core/state_container.cc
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

set(FEDEM_TEST_CORE_SOURCES
  test/core/contact/test_hertz_mindlin.cc
  test/core/geometry/test_mesh_contact.cc
  test/core/rig/test_wheel_simulation.cc
  test/core/rig/test_state_file.cc
  test/core/rig/test_checkpoint.cc
  test/core/rig/test_run_profile.cc
  test/core/dem/test_dem.cc
  test/core/dem/test_dem_physics.cc
  test/core/dem/test_dem_engine.cc
  test/core/bed/test_bed_generation.cc
  test/core/bed/test_consolidation.cc
  test/core/terrain/test_dem_terrain.cc
  test/core/terrain/test_wong_reece.cc
  test/core/dem/test_pair_batch.cc
  test/core/contact/test_rolling_resistance.cc
  test/core/contact/test_spin_mode.cc
  test/core/dem/test_sleep.cc
  test/core/lab/test_bevameter.cc
  test/core/dem/test_surface_neighbor_list.cc
  test/core/dem/test_half_kicks.cc
  test/core/dem/test_thread_partition.cc
  test/core/dem/test_slab_claims.cc
  test/core/dem/test_surface_history.cc)
set(FEDEM_TEST_IO_SOURCES
  test/io/test_scene_yaml.cc
  test/io/test_urdf_wheel.cc
  test/io/test_stl.cc
  test/io/test_particle_io.cc
  test/io/test_bed_maker.cc
  test/io/test_data_paths.cc)

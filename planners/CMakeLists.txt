# Two layers: global planners (grid search and the OMPL adapter) and local controllers (MPPI),
# so that a controller user never links OMPL.
add_subdirectory(global)
add_subdirectory(local)

# Generated piles for sda scene generate and sda benchmark: products and the drop-and-settle loop.
add_library(sda_worker_generator pile_generator.cc products.cc)
add_library(sda::worker_generator ALIAS sda_worker_generator)
target_link_libraries(sda_worker_generator
  PUBLIC sda::common_scene sda::common_search
  PRIVATE sda::worker_engines sda::options)

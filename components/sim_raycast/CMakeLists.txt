# Ray casting against a world: the static mesh through Intel Embree (private:
# its headers appear only in ray_caster.cc), moving bodies analytically.
flisp_library(flisp_sim_raycast SOURCES ray_caster.cc dynamic_intersect.cc LIBS Eigen3::Eigen)
target_link_libraries(flisp_sim_raycast PRIVATE embree)

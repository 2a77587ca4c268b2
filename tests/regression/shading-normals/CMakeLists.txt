# bdpt and pcbpt against path on a smooth-shaded mesh, whose shading normals differ from its
# geometric normals (the adjoint shading-normal correction of light subpaths).
lp_add_test(shading_normals_test LABELS regression SOURCES smooth_mesh_test.cpp)

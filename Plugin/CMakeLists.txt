# The ParaView plugin: the module of Filters/ (built here against ParaView's VTK) and its
# proxies. A new filter class needs its name in Filters/CMakeLists.txt and a proxy block
# in MultiMaterial.xml, nothing else.
paraview_add_plugin(MultiMaterial
  VERSION "${PROJECT_VERSION}"
  MODULES MultiMaterial::FiltersMultiMaterial
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/vtk.module"
  SERVER_MANAGER_XML MultiMaterial.xml
  XML_DOCUMENTATION OFF)

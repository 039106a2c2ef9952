# Tests of the PCD loader (components/pcd_io) on files written by PCL's own
# writer: every *_test.cc is one executable, pcd_io_<name>.
flisp_library(flisp_pcd_test_files SOURCES pcd_test_files.cc LIBS flisp_pcd_io ${PCL_LIBRARIES})
target_include_directories(flisp_pcd_test_files SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})

file(GLOB pcd_io_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(test_source ${pcd_io_tests})
  get_filename_component(test_name ${test_source} NAME_WE)
  flisp_test(pcd_io_${test_name} SOURCES ${test_source}
    LIBS flisp_pcd_io flisp_pcd_test_files flisp_test_support LABELS pcd_io TIMEOUT 60)
endforeach()

# tac2motion::model — soft-finger contact physics, MuJoCo-free; SUNDIALS CVODE.
find_path(SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)
foreach(lib cvode nvecserial sunmatrixband sunlinsolband)
  find_library(SUNDIALS_${lib}_LIBRARY sundials_${lib} REQUIRED)
  list(APPEND SUNDIALS_LIBRARIES ${SUNDIALS_${lib}_LIBRARY})
endforeach()
add_library(t2m_model
  contact_laws.cc
  soft_finger_model.cc
  sundials_handles.cc
)
add_library(tac2motion::model ALIAS t2m_model)
target_include_directories(t2m_model PUBLIC ${PROJECT_SOURCE_DIR} ${SUNDIALS_INCLUDE_DIR})
target_link_libraries(t2m_model PUBLIC tac2motion::common ${SUNDIALS_LIBRARIES})

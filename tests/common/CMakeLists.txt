t2m_add_test(common_test thread_pool_test.cc input_file_test.cc
  LIBS tac2motion::common)

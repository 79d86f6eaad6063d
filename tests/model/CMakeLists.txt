t2m_add_test(model_test soft_finger_test.cc LIBS tac2motion::model)

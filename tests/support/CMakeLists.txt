# Unit tests of the internal support library (support/): located JSON reading, the bounded
# read, the writer by kind of target, the staged run folder, text helpers.
fuzzynav_add_test(test_support test_json_location.cpp test_file.cpp test_text.cpp
                  LIBS fuzzynav_support)

// A shared library that exports no descriptor.
extern "C" int quicksand_test_not_a_plugin() { return 42; }

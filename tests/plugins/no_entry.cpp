// A shared library that is no graspack plugin.
extern "C" int some_function() { return 42; }

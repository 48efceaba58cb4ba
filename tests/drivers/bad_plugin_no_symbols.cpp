// A shared library that is not a graspd driver plugin (no factory symbols): the loader must say so.
extern "C" int someOtherFunction() { return 1; }

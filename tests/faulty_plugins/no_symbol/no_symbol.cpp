// A shared library in the plugin directory that is not a plugin: no irl_plugin alias.
extern "C" __attribute__((visibility("default"))) int irl_something_else() { return 42; }

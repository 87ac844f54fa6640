// In sanitizer builds (tools/sanitize.sh) every program carries this
// dlclose, which keeps shared libraries loaded to the end. The Vulkan
// loader unloads the driver and the validation layer at vkDestroyInstance;
// what their static data still points to would then be reported as leaked
// by a library LeakSanitizer can no longer name. Loaded, it stays reachable,
// and LeakSanitizer reports only what really is lost.
extern "C" int dlclose(void*) { return 0; }

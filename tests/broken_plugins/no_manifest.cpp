// A shared library that is no millsim plugin: it exports no millsim_get_manifest.
extern "C" __attribute__((visibility("default"))) int no_manifest_here(void) {
  return 1;
}

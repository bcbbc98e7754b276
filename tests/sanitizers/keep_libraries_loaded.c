/* Preloaded into the window's tests under `./run.sh sanitize`: dlclose does nothing, so every
 * library stays mapped until the process exits. The GL driver (Mesa's, loaded by the first GLX
 * context and unloaded when the last X connection closes) keeps allocations reachable only from
 * its own globals; once unloaded, LeakSanitizer sees them as leaks from "<unknown module>" that
 * no suppression can name. Kept loaded, they are reachable and not reported, while a real leak
 * in DiveNav's code still is. */
int dlclose(void* handle) {
  (void)handle;
  return 0;
}

// An empty shared library: the initramfs's stand-in for libraries a program put into the HIL guest
// links but never calls there (hil.py --stub-library; gazelight's OSMesa bench rows and SDL2 window).
// Lazy binding lets the program start without them.

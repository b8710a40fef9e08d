#pragma once
// The GL entry points (libepoxy), for this module's sources only: public headers keep GL out so
// that users of rubble::render need no GL headers.
#include <epoxy/gl.h>

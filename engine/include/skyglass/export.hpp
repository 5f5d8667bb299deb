#pragma once
// SKYGLASS_API marks what libskyglass exports; everything else in the library is
// hidden, so a host sees only this API (and its exception type's RTTI, which a
// catch across the library boundary needs).
#if defined(SKYGLASS_BUILDING_ENGINE)
#define SKYGLASS_API __attribute__((visibility("default")))
#else
#define SKYGLASS_API
#endif

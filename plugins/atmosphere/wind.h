/* wind.h - the fastest wind an atmosphere plugin takes (us1976's winds,
 * perturbed's standard deviations of a wind): header-only, as plugins
 * link nothing of each other's. */
#ifndef NUTATE_PLUGINS_WIND_H
#define NUTATE_PLUGINS_WIND_H

/* 10 km/s, over ten times the fastest winds known (Neptune's, some
 * 600 m/s; the Earth's, a few hundred m/s even in the thermosphere): no
 * wind a flight meets is refused, while a finite absurdity (1e300 m/s)
 * is refused where it is written instead of giving an infinite air speed
 * in the flight. */
#define NT_WIND_MAX 1e4 /* m/s */

#endif

#include <stdint.h>
#ifdef __AVR__
#include <avr/pgmspace.h>
#endif

#ifndef SAPPO_COMMON_DEFINITIONS
#define SAPPO_COMMON_DEFINITIONS
#ifdef __AVR__
#define SAPPO_PROGMEM PROGMEM /* tables stay in flash: read with pgm_read_*() */
#else
#define SAPPO_PROGMEM
#endif
#ifdef __GNUC__
#define SAPPO_UNUSED __attribute__((unused))
#else
#define SAPPO_UNUSED
#endif
#define SAPPO_POWER_MAINS         0U
#define SAPPO_POWER_BATTERY       1U
#define SAPPO_TRANSDUCER_HC_SR04  0U
#define SAPPO_TRANSDUCER_SRF02    1U
#define SAPPO_TRANSDUCER_LONG     2U
#define SAPPO_ROBOT_RADIO_ID      0U   /* beacons are 1..254 */
#define SAPPO_BROADCAST_RADIO_ID  255U
#endif

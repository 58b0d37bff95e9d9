/* The skeleton of a beacon's firmware for the ATmega328: it reads every field of its
 * beacon_<id>.h the way real firmware would, so that the test suite can check that the
 * generated headers compile with avr-gcc (as C, and as C++ like an Arduino sketch) and leave
 * the 2 KB of RAM alone. The hardware accesses are stand-ins (volatile sinks), not drivers.
 * config.h includes the beacon's header. */
#include <avr/io.h>
#include <avr/pgmspace.h>
#include <avr/sleep.h>
#include <stdint.h>

#include "config.h"

#ifdef __cplusplus
#define CHECK(condition, message) static_assert(condition, message)
#else
#define CHECK(condition, message) _Static_assert(condition, message)
#endif

CHECK(SAPPO_BEACON_ID >= 1 && SAPPO_BEACON_ID <= 254, "radio ids are 1..254");
CHECK(SAPPO_BEACON_ID != SAPPO_ROBOT_RADIO_ID && SAPPO_BEACON_ID != SAPPO_BROADCAST_RADIO_ID, "id");
CHECK(SAPPO_NRF_ADDRESS_WIDTH == 5, "nRF24L01 pipes of 5 bytes");
CHECK(SAPPO_NRF_CHANNEL <= 125, "nRF24L01 channels are 0..125");
CHECK(SAPPO_BEACON_TRANSDUCERS >= 1 && SAPPO_BEACON_TRANSDUCERS <= 16, "receivers");
CHECK(SAPPO_TOF_TIMEOUT_US > SAPPO_BEACON_RANGE_MM * 2UL, "the timeout allows the slowest sound");
CHECK(SAPPO_LISTEN_WINDOW_MS < SAPPO_SLEEP_PERIOD_MS, "listen less than sleep");
#if SAPPO_BEACON_POWER != SAPPO_POWER_MAINS && SAPPO_BEACON_POWER != SAPPO_POWER_BATTERY
#error "unknown power mode"
#endif

/* Stand-ins for the radio's and the timer's registers. */
static volatile uint8_t reg8;
static volatile uint16_t reg16;
static volatile uint32_t reg32;

/* One report per burst, sent to the robot over the nRF24L01. */
typedef struct {
  uint8_t beacon_id;
  uint8_t house_code;
  uint8_t receiver;
  uint8_t status;
  uint32_t tof_us;
} report_t;

static void nrf_setup(void) {
  uint8_t i;
  reg8 = SAPPO_NRF_CHANNEL;
  reg16 = SAPPO_NRF_FREQUENCY_MHZ;
  reg16 = SAPPO_NRF_DATA_RATE_KBPS;
  reg8 = SAPPO_NRF_CRC_BYTES;
  for (i = 0; i < SAPPO_NRF_ADDRESS_WIDTH; ++i) {
    reg8 = pgm_read_byte(&sappo_nrf_pipe_address[i]);   /* RX_ADDR_P1 */
    reg8 = pgm_read_byte(&sappo_nrf_robot_address[i]);  /* TX_ADDR */
  }
  /* RF24-style libraries take the address as one 40-bit number. */
  reg32 = (uint32_t)(SAPPO_NRF_PIPE_ADDRESS >> 8);
  reg32 = (uint32_t)(SAPPO_NRF_ROBOT_ADDRESS & 0xFFFFFFFFULL);
}

/* Waits for the 433 MHz frame of this house and returns when its timing mark passes. */
static uint8_t wait_for_sync(void) {
  uint8_t bit, code = 0;
  reg32 = SAPPO_SYNC_CARRIER_KHZ;
  for (bit = 0; bit < SAPPO_SYNC_PREAMBLE_BITS; ++bit) reg16 = SAPPO_SYNC_BIT_US;
  for (; bit < SAPPO_SYNC_MARK; ++bit) code = (uint8_t)((code << 1) | (reg8 & 1U));
  reg8 = SAPPO_SYNC_FRAME_BITS;
  return code == SAPPO_SYNC_HOUSE_CODE;
}

/* Times the burst: the first receiver to hear it, or the timeout. */
static report_t time_flight(void) {
  report_t r;
  uint32_t t = 0;
  uint8_t i;
  r.beacon_id = SAPPO_BEACON_ID;
  r.house_code = SAPPO_SYNC_HOUSE_CODE;
  r.receiver = 0xFF;
  r.status = 1;
  while (t < SAPPO_TOF_TIMEOUT_US && r.receiver == 0xFF) {
    for (i = 0; i < SAPPO_BEACON_TRANSDUCERS; ++i) {
      if (reg8 & (uint8_t)(1U << (i & 7))) r.receiver = i;
    }
    t += 4;
  }
  r.tof_us = t; /* raw: the robot subtracts SAPPO_SYNC_LATENCY_US */
  if (r.receiver != 0xFF) {
    r.status = 0;
    reg16 = pgm_read_word(&sappo_transducer_axis_cdeg[r.receiver]);
  }
  reg16 = SAPPO_MIN_CYCLE_MS;
  return r;
}

static void send(const report_t* r) {
  reg8 = r->beacon_id;
  reg8 = r->house_code;
  reg8 = r->receiver;
  reg8 = r->status;
  reg32 = r->tof_us;
}

/* The beacon's description, for a service command: from flash, not RAM. */
static void describe(void) {
  const char* name = PSTR(SAPPO_BEACON_NAME);
  const char* room = PSTR(SAPPO_BEACON_ROOM_NAME);
  while (pgm_read_byte(name)) reg8 = pgm_read_byte(name++);
  while (pgm_read_byte(room)) reg8 = pgm_read_byte(room++);
  reg8 = SAPPO_BEACON_ROOM;
  reg32 = (uint32_t)SAPPO_BEACON_X_MM;
  reg32 = (uint32_t)SAPPO_BEACON_Y_MM;
  reg16 = (uint16_t)SAPPO_BEACON_Z_MM;
  reg16 = SAPPO_BEACON_YAW_CDEG;
  reg16 = SAPPO_BEACON_ARC_CDEG;
  reg16 = (uint16_t)SAPPO_BEACON_TILT_CDEG;
  reg16 = SAPPO_BEACON_CONE_CDEG;
  reg8 = SAPPO_BEACON_TRANSDUCER;
  reg8 = SAPPO_BEACON_FACES_PER_TURN;
  reg32 = SAPPO_BEACON_SIDE_UM;
  reg32 = SAPPO_BEACON_RANGE_MM;
  reg16 = (uint16_t)SAPPO_TOF_COLDEST_CDEGC;
  reg32 = (uint32_t)SAPPO_SYNC_LATENCY_US;
}

int main(void) {
  uint32_t idle_ms = 0;
  nrf_setup();
  describe();
  for (;;) {
#if SAPPO_BEACON_POWER == SAPPO_POWER_BATTERY
    /* Seed §10.5: power-down, wake to listen, stay awake while the robot asks. */
    if (idle_ms >= SAPPO_IDLE_TIMEOUT_MS) {
      set_sleep_mode(SLEEP_MODE_PWR_DOWN);
      reg16 = SAPPO_SLEEP_PERIOD_MS; /* watchdog period */
      sleep_mode();
      reg16 = SAPPO_LISTEN_WINDOW_MS;
      if (!(reg8 & 1U)) continue; /* no wake request heard */
      idle_ms = 0;
    }
#endif
    if (wait_for_sync()) {
      report_t r = time_flight();
      send(&r);
      idle_ms = 0;
    } else {
      idle_ms += SAPPO_MIN_CYCLE_MS;
    }
  }
}

# The light rig's firmware (ATmega328P, plain avr-libc) and its firmware-in-the-loop test.
#
# The ELF is built with avr-gcc and avr-libc directly (Debian gcc-avr, avr-libc): the firmware
# uses the UART, a timer and the watchdog and needs neither the Arduino core nor arduino-mk. It
# carries no .mmcu section (the simavr harness, sim/avr_sim.cpp, sets the ATmega328P at 16 MHz
# itself), so that the ELF simavr runs is byte for byte the one that is flashed:
#   avrdude -p m328p -c arduino -P /dev/ttyACM0 -U flash:w:globalswarm-lights.hex
# `cmake --install` puts the .hex in share/globalswarm/firmware/.

# The protocol parser, for the host too (fake firmware, tests, the firmware_commands fuzz target).
add_library(gs_hardware_protocol STATIC protocol.c)
target_include_directories(gs_hardware_protocol PUBLIC ${GS_SOURCE_DIR})
set_target_properties(gs_hardware_protocol PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      POSITION_INDEPENDENT_CODE ON)

gs_add_test(hardware_protocol_test
  SOURCES protocol_test.cpp
  LIBS gs_hardware_protocol)

find_program(GS_AVR_GCC avr-gcc)
find_program(GS_AVR_OBJCOPY avr-objcopy)
find_program(GS_AVR_SIZE avr-size)
find_path(GS_AVR_LIBC_INCLUDE avr/io.h PATHS /usr/lib/avr/include /usr/avr/include NO_DEFAULT_PATH)

set(GS_FIRMWARE_ELF ${CMAKE_CURRENT_BINARY_DIR}/globalswarm-lights.elf)
set(GS_FIRMWARE_ELF ${GS_FIRMWARE_ELF} PARENT_SCOPE)
if(GS_AVR_GCC AND GS_AVR_OBJCOPY AND GS_AVR_LIBC_INCLUDE)
  set(fw_sources ${CMAKE_CURRENT_SOURCE_DIR}/lights.c ${CMAKE_CURRENT_SOURCE_DIR}/protocol.c)
  set(fw_hex ${CMAKE_CURRENT_BINARY_DIR}/globalswarm-lights.hex)
  add_custom_command(
    OUTPUT ${GS_FIRMWARE_ELF} ${fw_hex}
    COMMAND ${GS_AVR_GCC} -mmcu=atmega328p -DF_CPU=16000000UL -Os -std=gnu99 -Wall -Wextra -Werror
            -ffunction-sections -fdata-sections -Wl,--gc-sections
            -I${CMAKE_CURRENT_SOURCE_DIR} ${fw_sources} -o ${GS_FIRMWARE_ELF}
    COMMAND ${GS_AVR_OBJCOPY} -O ihex -R .eeprom ${GS_FIRMWARE_ELF} ${fw_hex}
    COMMAND ${GS_AVR_SIZE} ${GS_FIRMWARE_ELF}
    DEPENDS ${fw_sources} ${CMAKE_CURRENT_SOURCE_DIR}/protocol.h
    COMMENT "Building the light rig firmware (avr-gcc, ATmega328P)"
    VERBATIM)
  add_custom_target(gs_firmware ALL DEPENDS ${GS_FIRMWARE_ELF} ${fw_hex})
  install(FILES ${fw_hex} DESTINATION ${CMAKE_INSTALL_DATADIR}/globalswarm/firmware)
  set(GS_HAVE_FIRMWARE ON PARENT_SCOPE)
else()
  message(STATUS "hardware: avr-gcc or avr-libc not found: the firmware target is skipped "
                 "(apt-get install gcc-avr avr-libc), and so is the simavr test (a failure under GS_REQUIRE_ALL=1)")
  set(GS_HAVE_FIRMWARE OFF PARENT_SCOPE)
endif()

# The USB device stack on a fake controller: enumeration, standard requests, the frame paths. The
# tests speak to it with the host's HID report splitting (radbake_transport).
radbake_test_binary(usb
  SOURCES fake_dcd.cpp enumeration_test.cpp standard_requests_test.cpp link_test.cpp halt_recovery_test.cpp
          reset_interface_test.cpp
  LINKS radbake_usb radbake_session radbake_transport)

# The wire (shared/): messages and the HID report framing both sides use.
radbake_test_binary(protocol SOURCES messages_test.cpp hid_report_test.cpp LINKS radbake_protocol)

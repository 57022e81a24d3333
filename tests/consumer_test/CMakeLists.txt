# tests/consumer_test

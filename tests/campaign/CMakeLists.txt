marsupial_test(campaign_campaign_file_test
  SOURCES campaign_file_test.cpp
  DEPS marsupial::campaign
  LABEL unit)

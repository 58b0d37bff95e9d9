# Sweet Home 3D homes: the mapping rule by rule on homes the tests write, the round trip through
# an export, the bad inputs, and Debian's example homes (tests/data/sweethome/).
sappo_add_test(test_sweethome_import SOURCES test_import.cpp LIBS sappo::sweethome Libzip::zip)
sappo_add_test(test_sweethome_cli SOURCES test_cli.cpp LIBS sappo_test_support sappo::sweethome Libzip::zip pugixml::pugixml)
sappo_add_test(test_sweethome_examples SOURCES test_examples.cpp LIBS sappo_test_support sappo::sweethome pugixml::pugixml LABELS slow)
find_package(ZLIB REQUIRED)
sappo_add_test(test_sweethome_hostile SOURCES test_hostile.cpp test_hostile_accepted.cpp
               LIBS sappo_test_support sappo::sweethome Libzip::zip pugixml::pugixml ZLIB::ZLIB LABELS slow)

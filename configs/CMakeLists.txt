# configs: the parameter files of the paper's scenarios (*.yaml) and the library that reads them
# (quadcert_config): the schema-checked YAML reader, the Config (a controllers::Scenario plus its
# provenance and the settings of every analysis) and the section readers.
find_package(OpenSSL REQUIRED)
quadcert_library(NAME quadcert_config DEPS quadcert_analysis quadcert_proofs_numeric yaml-cpp
                 PRIVATE_DEPS OpenSSL::Crypto)
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/paper_s1.yaml ${CMAKE_CURRENT_SOURCE_DIR}/paper_s2.yaml
              ${CMAKE_CURRENT_SOURCE_DIR}/paper_fig3.yaml ${CMAKE_CURRENT_SOURCE_DIR}/crazyflie21_wind.yaml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/quadcert/configs)

# controllers: NDI, FACM, FDOACM (12)-(16), the FDO (30)-(31), the CCFNTSM and homogeneous-observer
# baselines, and the closed-loop simulation.
quadcert_library(NAME quadcert_controllers DEPS quadcert_model)

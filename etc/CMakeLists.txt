# The environment script and the tutorials' run functions, installed beside the tutorials
# (<prefix>/share/pendular/etc, tutorials in <prefix>/share/pendular/tutorials): etc/bashrc
# finds <prefix>/bin from there, and an installed tutorial finds ../../../etc as in the tree.
install(FILES bashrc pendularFunctions caseOutputs DESTINATION ${PENDULAR_INSTALL_DATADIR}/etc)

# The ParaView plugin comes with its own issue; nothing is built here yet.

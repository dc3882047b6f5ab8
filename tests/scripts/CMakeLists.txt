# tests of issue area: scripts

# tests of issue area: reliability

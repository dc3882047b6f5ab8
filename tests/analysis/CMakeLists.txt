# tests of issue area: analysis

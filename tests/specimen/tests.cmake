# tests of this folder are added here

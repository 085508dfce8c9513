<?xml version="1.0"?>
<package format="2">
  <name>regrasp_tamp</name>
  <version>0.1.0</version>
  <description>SDFormat models of the regrasp_tamp station: gripper and table.</description>
  <maintainer email="dev@regrasp-tamp.invalid">regrasp_tamp developers</maintainer>
  <license>BSD-3-Clause</license>
</package>

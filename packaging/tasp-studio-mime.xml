<?xml version="1.0" encoding="UTF-8"?>
<!-- TASP project files (docs/project-format.md), opened by tasp-studio.
     The shipped projects are all named project.yaml: the literal glob wins
     over the generic *.yaml one, so other YAML files stay YAML. Projects
     saved under another name can use the *.tasp.yaml suffix. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-tasp-project">
    <comment>TASP project</comment>
    <sub-class-of type="application/x-yaml"/>
    <generic-icon name="text-x-generic"/>
    <glob pattern="project.yaml" case-sensitive="true"/>
    <glob pattern="*.tasp.yaml"/>
  </mime-type>
</mime-info>

// Shared by the fuzz targets: nothing yet but the registrations mgr_core links in.

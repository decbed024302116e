"""Reading and acquiring trial data: contract C3D files, dataset folders, figshare downloads."""

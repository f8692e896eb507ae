namespace gazelight::lighting {}
